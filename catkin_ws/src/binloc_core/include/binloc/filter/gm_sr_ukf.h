#pragma once
// The Gaussian-mixture square-root UKF of stage 2 (seed paper section 2.2, its refs [14], [16];
// design.md section 3). State: the source position s = (x, y) in the head frame. The posterior
// is a weighted sum of Gaussians ("hypotheses"), each held in square-root form.
//   predict: s' = R(-dphi) (s - (dx, dy)) + w, the head motion measured in its previous frame;
//            linear in s, so each factor is rotated exactly; w = odometry error + source motion.
//   update:  the window's likelihood mixture sum_j c_j N(theta; mu_j, sigma_j^2) with
//            theta = atan2(y, x); every (hypothesis i, component j) pair gets a square-root UKF
//            update and the weight w_i c_j N(mu_j; theta_hat_ij, S_ij), S_ij = P_zz,ij + sigma_j^2; then prune,
//            merge, and keep the heaviest.
//   The first non-empty update self-initialises the mixture along each peak's bearing; a window
//   that no hypothesis can explain is gated out, and consistent evidence of a source elsewhere
//   (outlier windows that agree on a bearing, ReinitEvidence) starts the filter over.
// Bad numbers never poison it (issue 11): a likelihood with a non-finite or zero-width
// component, a non-finite head motion, a pair update whose innovation is undefined or whose
// covariance downdate fails, and a hypothesis whose numbers became non-finite or singular are
// each detected, skipped (the window or the prior kept, or the hypothesis dropped) and counted
// in health(); the mixture stays finite and normalised, and if nothing usable is left the
// filter starts over.
// predict() and update() do not allocate: all storage is reserved at construction.
#include <cstdint>
#include <vector>

#include "binloc/common/gaussian_mixture.h"
#include "binloc/common/pose2.h"
#include "binloc/filter/filter_health.h"
#include "binloc/filter/filter_params.h"
#include "binloc/filter/innovation_consistency.h"
#include "binloc/filter/likelihood_mixture.h"
#include "binloc/filter/reinit_evidence.h"
#include "binloc/filter/sqrt_ukf.h"

namespace binloc {

class GmSrUkf {
 public:
  /// Throws std::invalid_argument when params.validate() is not empty. `measurement` is the
  /// azimuth; another function (e.g. a linear one in tests) uses the same square-root updates,
  /// but the self-initialisation always places hypotheses along bearings.
  explicit GmSrUkf(const FilterParams& params, MeasurementFunction measurement = bearing);

  /// Moves every hypothesis by the head displacement `head_motion` (expressed in the previous
  /// head frame) over dt seconds. No effect before initialisation.
  void predict(const Pose2& head_motion, double dt);
  /// Assimilates one active window. An empty mixture (no curved peak) changes nothing.
  void update(const LikelihoodMixture& likelihood);
  /// Starts from a given prior instead of self-initialising. Throws std::invalid_argument
  /// unless every weight is finite and > 0 and every covariance positive definite and in range.
  void initialise(const Mixture& prior);
  void reset();

  bool initialised() const { return !tracks_.empty(); }
  /// The hypotheses, weights normalised (empty before initialisation).
  const Mixture& hypotheses() const { return mixture_; }
  /// The hypotheses in square-root form, in the same order.
  const SqrtGaussian2& sqrtHypothesis(int i) const { return tracks_[i].g; }
  Gaussian2 momentMatched() const;
  /// Index of the heaviest hypothesis; -1 before initialisation.
  int mostProbable() const;
  /// Entropy of the moment-matched Gaussian, nats; NaN before initialisation.
  double entropy() const;
  /// log of the last update's predicted likelihood sum_ij w_i c_j N(...) (0 for a self-initialisation).
  double lastLogEvidence() const { return last_log_evidence_; }
  /// The numerical faults met, the outlier windows and the re-initialisations since
  /// construction, by cause (reset() keeps the counts).
  const FilterHealth& health() const { return health_; }
  const FilterParams& params() const { return params_; }

 private:
  friend struct GmSrUkfFaultInjection;  // test/filter: corrupts hypotheses in place
  struct Track {
    double log_weight = 0.0;
    SqrtGaussian2 g;
    int group = -1;  // merge bookkeeping
  };

  void selfInitialise(const LikelihoodMixture& likelihood);
  static bool usable(const Track& t);
  /// Drops the hypotheses that are not usable (counted); resets the filter when none is left.
  /// Returns whether the filter is (still) initialised.
  bool keepUsable();
  /// Normalises the weights in the log domain; false (weights untouched) when they cannot be:
  /// all zero (-inf), one +inf, or one NaN. `log_total` receives the log of their sum.
  static bool normaliseLogWeights(std::vector<Track>& tracks, double* log_total = nullptr);
  void pruneMergeAndCap();
  void enforceRangeFloor();
  /// Applies InnovationConsistency's inflation and bearing walk; false when nothing usable is left.
  bool adaptToMismatch();
  void reopenFrontBack();
  void publish();

  FilterParams params_;
  MeasurementFunction measurement_;
  UnscentedWeights weights_;
  std::vector<Track> tracks_;      // the posterior
  std::vector<Track> candidates_;  // scratch: updated pairs before pruning and merging
  Mixture mixture_;                // tracks_ with explicit covariances, for the callers
  double last_log_evidence_ = 0.0;
  FilterHealth health_;
  ReinitEvidence reinit_evidence_;  // the outlier windows since the last assimilated one
  InnovationConsistency consistency_;
  struct PairStats {
    double innovation, innovation_var, measurement_var;
    bool front;
  };
  std::vector<PairStats> pair_stats_;  // scratch, beside candidates_
};

}  // namespace binloc
