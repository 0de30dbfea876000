#pragma once
// Parameters of the GMsrUKF (design.md section 3). Defaults suit the KEMAR head at 20 Hz.
#include <string>

#include "binloc/filter/likelihood_mixture.h"

namespace binloc {

struct FilterParams {
  // Process noise. Odometry error grows like a random walk with the distance moved, so it is
  // given as a variance per unit of motion, independent of the filter rate.
  double odometry_translation_variance = 2.5e-4;  ///< m^2 per metre travelled (isotropic)
  double odometry_rotation_variance = 2.5e-4;     ///< rad^2 per radian turned
  double source_motion_density = 0.0;             ///< m^2/s: random-walk source motion (0 = static source)

  // Self-initialisation: hypotheses along each likelihood peak's bearing, log-spaced in range.
  double range_min = 0.5;  ///< m
  double range_max = 5.0;  ///< m
  int range_count = 10;
  /// m: no hypothesis nearer than this to the head centre (the source is outside the head and
  /// the robot), enforced after every update.
  double range_floor = 0.25;
  /// Radial standard deviation of each initial hypothesis, as a fraction of the local gap
  /// between neighbouring ranges (0.5: neighbours touch at one sigma).
  double initial_radial_sigma_per_spacing = 0.5;

  // Mixture management.
  double prune_weight = 1e-4;   ///< hypotheses lighter than this (normalised) are dropped
  int max_hypotheses = 64;      ///< the heaviest are kept
  double merge_distance = 1.0;  ///< Mahalanobis distance under which a hypothesis joins a heavier one
  // Outliers and a source that jumps. A window whose every peak lies more than
  // outlier_gate_sigma innovation standard deviations from every hypothesis is an outlier: it
  // is not assimilated (a UKF update would drag the hypotheses along their bearing towards a
  // direction they cannot explain and collapse them there). The filter starts over from an
  // outlier window only on evidence that a source is really there (another talker, the source
  // carried away, or a start from stale audio): reinit_after_outliers outlier windows within
  // reinit_window seconds whose strongest peaks agree within reinit_tolerance (ReinitEvidence).
  // Noise false alarms and a silent source's leftovers are scattered and never make it.
  double outlier_gate_sigma = 6.0;
  int reinit_after_outliers = 5;
  double reinit_window = 1.5;     ///< s
  double reinit_tolerance = 0.1;  ///< rad (5.7 deg): stage 1's spread at low SNR, and the nominal-range error

  // Honest covariance under model mismatch (InnovationConsistency): the predicted covariances
  // grow when the innovations of the last innovation_memory windows are larger than the filter
  // predicts, by at most max_inflation per window.
  double innovation_memory = 20.0;  ///< windows (1 s at 20 Hz)
  double max_inflation = 1.5;
  /// When the lateral angle drifts against the motion while front/back is resolved, each
  /// hypothesis's front/back mirror comes back with this share of its weight.
  double front_back_reopen_weight = 0.1;

  // Scaled unscented transform (alpha, beta, kappa); n + kappa = 3 matches a Gaussian's kurtosis.
  double ukf_alpha = 1.0;
  double ukf_beta = 0.0;
  double ukf_kappa = 1.0;

  LikelihoodMixtureParams likelihood;

  /// Empty when valid, otherwise one line naming every bad parameter.
  std::string validate() const;
  /// The `filter` section of a parameter file; the mixture's keys sit in `likelihood_mixture`.
  static const ParamTable<FilterParams>& table();
};

}  // namespace binloc
