#include "binloc/filter/filter_params.h"

#include "binloc/filter/reinit_evidence.h"
#include "binloc/rt/angles.h"

namespace binloc {

const ParamTable<FilterParams>& FilterParams::table() {
  using P = FilterParams;
  static const ParamTable<P> t =
      ParamTable<P>("filter")
          .real("odometry_translation_variance", &P::odometry_translation_variance, atLeast(0.0), "m^2/m",
                "odometry error variance per metre travelled")
          .real("odometry_rotation_variance", &P::odometry_rotation_variance, atLeast(0.0), "rad^2/rad",
                "odometry error variance per radian turned")
          .real("source_motion_density", &P::source_motion_density, atLeast(0.0), "m^2/s",
                "random-walk source motion (0: a static source)")
          .real("range_min", &P::range_min, above(0.0), "m", "nearest initial hypothesis")
          .real("range_max", &P::range_max, above(0.0), "m", "farthest initial hypothesis")
          .real("range_floor", &P::range_floor, atLeast(0.0), "m",
                "no hypothesis nearer than this (the source is outside the head)")
          .integer("range_count", &P::range_count, atLeast(2), "", "initial hypotheses per likelihood peak")
          .real("initial_radial_sigma_per_spacing", &P::initial_radial_sigma_per_spacing, above(0.0), "",
                "radial sigma of an initial hypothesis, per gap between neighbouring ranges")
          .real("prune_weight", &P::prune_weight, closedOpen(0.0, 1.0), "", "lighter hypotheses are dropped")
          .integer("max_hypotheses", &P::max_hypotheses, atLeast(1), "", "the heaviest are kept")
          .real("merge_distance", &P::merge_distance, atLeast(0.0), "",
                "Mahalanobis distance under which a hypothesis joins a heavier one")
          .real("outlier_gate_sigma", &P::outlier_gate_sigma, above(0.0), "",
                "innovation sigmas beyond which a window is an outlier")
          .integer("reinit_after_outliers", &P::reinit_after_outliers, closed(1, ReinitEvidence::kCapacity), "",
                   "outlier windows agreeing on a bearing after which the filter starts over")
          .real("reinit_window", &P::reinit_window, above(0.0), "s",
                "the agreeing outlier windows must fall within this time")
          .real("reinit_tolerance", &P::reinit_tolerance, open(0.0, kPi), "rad",
                "outlier peaks this close (or to each other's mirror) agree")
          .real("innovation_memory", &P::innovation_memory, atLeast(1.0), "windows",
                "exponential memory of the innovation statistics that inflate the covariance")
          .real("max_inflation", &P::max_inflation, atLeast(1.0), "",
                "largest covariance inflation per window (1: no adaptation to model mismatch)")
          .real("front_back_reopen_weight", &P::front_back_reopen_weight, open(0.0, 1.0), "",
                "share of weight a mirror gets back when the lateral angle drifts against the motion")
          .real("ukf_alpha", &P::ukf_alpha, above(0.0), "", "unscented transform spread")
          .real("ukf_beta", &P::ukf_beta, anyFinite(), "", "unscented transform prior knowledge")
          .real("ukf_kappa", &P::ukf_kappa, above(-2.0), "", "unscented transform scaling (n + kappa > 0, n = 2)")
          .nest("likelihood_mixture", &P::likelihood, LikelihoodMixtureParams::table())
          .check([](const P& p) {
            return p.range_max > p.range_min
                       ? std::string()
                       : "need range_min < range_max: lower range_min below " + formatNumber(p.range_max) + " m";
          });
  return t;
}

std::string FilterParams::validate() const { return table().validate(*this); }

}  // namespace binloc
