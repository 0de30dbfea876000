#pragma once
// The measurement of the GMsrUKF: one window's azimuth pseudo-likelihood approximated by a small
// wrapped Gaussian mixture in azimuth, p(y | theta) ~ sum_j c_j N(theta; mu_j, sigma_j^2)
// (design.md section 3). Fixed capacity, so that the real-time path never allocates.
#include <array>
#include <string>
#include <vector>

#include "binloc/common/param_table.h"

namespace binloc {

struct LikelihoodComponent {
  double mean = 0.0;    ///< azimuth of the peak, rad in (-pi, pi]
  double sigma = 0.0;   ///< standard deviation, rad
  double weight = 0.0;  ///< share of the likelihood's mass; the components' weights sum to one
};

struct LikelihoodMixture {
  static constexpr int kCapacity = 8;
  std::array<LikelihoodComponent, kCapacity> components{};
  int count = 0;
  /// Grid points whose log-likelihood was NaN or +inf, skipped by approximateLikelihood (a
  /// well-behaved stage 1 never gives any; GmSrUkf::update counts them in its health). -inf,
  /// a zero likelihood, is a legitimate value and not counted.
  int invalid_points = 0;

  bool empty() const { return count == 0; }
  const LikelihoodComponent* begin() const { return components.data(); }
  const LikelihoodComponent* end() const { return components.data() + count; }
  void clear() {
    count = 0;
    invalid_points = 0;
  }
  /// Appends a component; returns false (and ignores it) when full.
  bool add(const LikelihoodComponent& c);
};

struct LikelihoodMixtureParams {
  int max_components = 4;  ///< at most LikelihoodMixture::kCapacity
  /// The log-likelihood is divided by this before fitting. Stage 1 sums over every
  /// time-frequency bin as if they were independent and its HRTF is never exactly the head's,
  /// so its curvature overstates the information; > 1 tempers it.
  double temperature = 1.0;
  /// Width floor, rad (2 deg). The curvature alone is the right width only when the HRTF is
  /// the head's and audio and poses are exactly aligned (rendered offline scenes: 0.2 deg at
  /// 20 dB SNR, matched by the errors); on a running system HRTF mismatch and pose timing make
  /// it overconfident (the closed-loop rostest then ends Localize 10 cm off with a 2 cm sigma).
  double min_sigma = 0.035;
  double max_sigma = 0.5;           ///< rad: wider peaks are clamped (a flat peak carries little)
  double min_relative_mass = 1e-3;  ///< peaks with less mass than this times the largest are dropped
  /// How much of the front/back contrast of the likelihood the filter believes, in [0, 1].
  /// The interaural cues are front/back symmetric; the contrast between a peak and its mirror
  /// comes from the pinna (spectral) cues, which depend on how well the HRTF matches the head
  /// (its pinna, its mounting, the room) and are persistent from window to window: multiplied
  /// over windows, a systematic model error would become certainty. With a value below one each
  /// peak comes with a component at its exact mirror, of the same width, and the log-mass
  /// contrast between them (from the mirror-side peak, or the likelihood at the mirror if it
  /// has no peak there) is scaled by pinna_trust: 0 (the default) leaves front/back to the head
  /// motion, as in the seed paper; 1 keeps the likelihood's peaks as they are.
  double pinna_trust = 0.0;
  /// A peak within this of another's mirror is its mirror-side peak (the KEMAR's mirror peaks
  /// lie 2 to 3 deg off the exact mirror), rad.
  double mirror_tolerance = 0.175;

  std::string validate() const;
  /// The `likelihood_mixture` map of the `filter` section.
  static const ParamTable<LikelihoodMixtureParams>& table();
};

/// Approximates a log pseudo-likelihood sampled on an azimuth grid (ascending, rad; a grid that
/// spans the whole circle is treated as circular). Peaks are the local maxima, refined by a
/// parabola through the three grid points around each; the width is the curvature there
/// (sigma^2 = -1 / L''), the weight the Laplace mass exp(L_peak) sqrt(2 pi) sigma, front/back
/// pairs formed as pinna_trust says. The heaviest max_components are kept (a pair whole),
/// weights normalised. A likelihood without a curved peak
/// (flat) gives an empty mixture: no information. Non-finite log-likelihood values never form
/// or shape a peak, so every component is finite; NaN and +inf are counted in out.invalid_points.
void approximateLikelihood(const std::vector<double>& azimuth, const std::vector<double>& log_likelihood,
                           const LikelihoodMixtureParams& params, LikelihoodMixture* out);

inline LikelihoodMixture approximateLikelihood(const std::vector<double>& azimuth,
                                               const std::vector<double>& log_likelihood,
                                               const LikelihoodMixtureParams& params) {
  LikelihoodMixture out;
  approximateLikelihood(azimuth, log_likelihood, params, &out);
  return out;
}

}  // namespace binloc
