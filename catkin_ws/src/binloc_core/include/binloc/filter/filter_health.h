#pragma once
// The numerical faults the GMsrUKF met and survived, counted by cause (issue 11: bad numbers
// never poison the filter). Each fault is detected where it arises, the faulty piece is skipped
// and the mixture stays finite and normalised; these counts tell how often that happened.
// A plain value (no allocation): the real-time component copies it into its state port.
#include <cstdint>

namespace binloc {

struct FilterHealth {
  /// Grid points of the windows' log-likelihoods that were NaN or +inf (skipped when the
  /// likelihood was approximated; LikelihoodMixture::invalid_points).
  std::uint64_t invalid_likelihood_points = 0;
  /// Likelihood components with a non-finite mean, or a sigma or weight that is not finite and
  /// > 0 (a zero-width likelihood cannot be assimilated); their window's update is skipped.
  std::uint64_t rejected_components = 0;
  /// predict() calls with a non-finite head motion or dt: skipped, the mixture kept.
  std::uint64_t rejected_motions = 0;
  /// (hypothesis, component) updates whose predicted measurement or innovation variance was not
  /// finite and > 0: the pair carries no evidence and is left out.
  std::uint64_t failed_innovations = 0;
  /// (hypothesis, component) updates whose square-root covariance downdate failed (it would
  /// lose positive definiteness): the prior hypothesis is kept, weighted by its predicted
  /// likelihood, which is still well defined.
  std::uint64_t failed_downdates = 0;
  /// Hypotheses whose mean, weight or square-root covariance became non-finite or singular
  /// (zero variance in some direction, or a covariance out of double range): removed.
  std::uint64_t dropped_hypotheses = 0;
  /// update() calls that left the mixture as it was: no usable component, no pair updated, or
  /// weights that could not be normalised.
  std::uint64_t skipped_updates = 0;
  /// The faults emptied the mixture: the filter went back to uninitialised (it self-initialises
  /// from the next active window).
  std::uint64_t resets = 0;

  // Not faults: what the outlier gate did with windows the hypotheses cannot explain (counted
  // here so that every window the filter did not assimilate, and every restart, is seen).
  /// Active windows not assimilated: every peak outside outlier_gate_sigma of every hypothesis.
  std::uint64_t outlier_windows = 0;
  /// Restarts from an outlier window on consistent evidence of a source elsewhere
  /// (ReinitEvidence): the posterior went back to a self-initialised prior.
  std::uint64_t reinitialisations = 0;

  /// The numerical faults (the outlier gate's counts are not faults).
  std::uint64_t total() const {
    return invalid_likelihood_points + rejected_components + rejected_motions + failed_innovations + failed_downdates +
           dropped_hypotheses + skipped_updates + resets;
  }
};

}  // namespace binloc
