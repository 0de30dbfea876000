#include "binloc/control/controller_params.h"

#include <stdexcept>

#include "binloc/control/horizon_planner.h"

namespace binloc {
namespace {

struct StrategyName {
  Strategy strategy;
  const char* name;
};
constexpr StrategyName kStrategies[] = {{Strategy::kStatic, "static"},
                                        {Strategy::kRotation, "rotation"},
                                        {Strategy::kCircular, "circular"},
                                        {Strategy::kInfoGradient, "info_gradient"},
                                        {Strategy::kInfoHorizon, "info_horizon"}};

}  // namespace

Strategy parseStrategy(const std::string& name) {
  for (const auto& s : kStrategies)
    if (name == s.name) return s.strategy;
  throw std::invalid_argument("unknown strategy '" + name +
                              "' (expected one of: static, rotation, circular, info_gradient, info_horizon)");
}

const char* strategyName(Strategy strategy) {
  for (const auto& s : kStrategies)
    if (s.strategy == strategy) return s.name;
  return "?";
}

BaseKind parseBaseKind(const std::string& name) {
  if (name == "holonomic") return BaseKind::kHolonomic;
  if (name == "differential") return BaseKind::kDifferential;
  throw std::invalid_argument("unknown base kind '" + name + "' (expected holonomic or differential)");
}

const ParamTable<MotionLimits>& MotionLimits::table() {
  using P = MotionLimits;
  static const ParamTable<P> t =
      ParamTable<P>("limits")
          .real("max_linear_speed", &P::max_linear_speed, above(0.0), "m/s",
                "norm of the head's translational velocity")
          .real("max_linear_accel", &P::max_linear_accel, above(0.0), "m/s^2", "head translational acceleration")
          .real("max_yaw_rate", &P::max_yaw_rate, above(0.0), "rad/s", "head (neck + base) yaw rate")
          .real("max_yaw_accel", &P::max_yaw_accel, above(0.0), "rad/s^2", "head yaw acceleration")
          .real("max_base_yaw_rate", &P::max_base_yaw_rate, above(0.0), "rad/s", "base yaw rate")
          .real("neck_centering_gain", &P::neck_centering_gain, atLeast(0.0), "1/s",
                "rate at which the base brings the neck (the yaw joint) back to 0");
  return t;
}

const ParamTable<ControllerParams>& ControllerParams::table() {
  using P = ControllerParams;
  static const ParamTable<P> t =
      ParamTable<P>("controller")
          .text("strategy", &P::strategy, "static, rotation, circular, info_gradient or info_horizon")
          .real("period", &P::period, openClosed(0.0, 1.0), "s", "control period")
          .choice("base", &P::base, {{"holonomic", BaseKind::kHolonomic}, {"differential", BaseKind::kDifferential}},
                  "kind of mobile base")
          .nest("limits", &P::limits, MotionLimits::table())
          .boolean("use_most_probable", &P::use_most_probable,
                   "belief of the strategies: the most probable hypothesis instead of the moment-matched Gaussian")
          .real("itd_noise_std", &P::itd_noise_std, above(0.0), "s", "exploration measurement noise")
          .real("ukf_alpha", &P::ukf_alpha, openClosed(0.0, 1.0), "", "unscented transform spread")
          .real("ukf_beta", &P::ukf_beta, anyFinite(), "", "unscented transform prior knowledge")
          .real("ukf_kappa", &P::ukf_kappa, above(-2.0), "", "unscented transform scaling (n + kappa > 0, n = 2)")
          .real("keep_out_radius", &P::keep_out_radius, atLeast(0.0), "m",
                "the head keeps this far from every heavy hypothesis")
          .real("keep_out_min_weight", &P::keep_out_min_weight, closedOpen(0.0, 1.0), "",
                "hypotheses lighter than this do not keep the head out")
          .real("rotation_rate", &P::rotation_rate, anyFinite(), "rad/s", "strategy rotation")
          .real("circular_speed", &P::circular_speed, anyFinite(), "m/s", "strategy circular, tangential")
          .real("circular_facing_gain", &P::circular_facing_gain, atLeast(0.0), "1/s",
                "strategy circular: turns the head towards the estimate")
          .integer("horizon_steps", &P::horizon_steps, closed(1, HorizonPlanner::kMaxSteps), "",
                   "info_horizon: control periods looked ahead")
          .integer("horizon_segments", &P::horizon_segments, closed(1, HorizonPlanner::kMaxSegments), "",
                   "info_horizon: constant-velocity pieces of the plan")
          .integer("horizon_max_hypotheses", &P::horizon_max_hypotheses, closed(1, HorizonPlanner::kMaxHypotheses), "",
                   "info_horizon: heaviest hypotheses simulated")
          .integer("horizon_refine_iterations", &P::horizon_refine_iterations, closed(0, 10), "",
                   "info_horizon: coordinate-descent sweeps after the grid search")
          .real("measurements_per_step", &P::measurements_per_step, above(0.0), "", "filter updates per control period")
          .check([](const P& p) { return validateJoints(p.joints); })
          .check([](const P& p) {
            try {
              parseStrategy(p.strategy);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          });
  return t;
}

std::string ControllerParams::validate() const { return table().validate(*this); }

}  // namespace binloc
