#include "binloc/control/controller_params.h"

#include <sstream>
#include <stdexcept>

#include "binloc/control/horizon_planner.h"

namespace binloc {
namespace {

struct StrategyName {
  Strategy strategy;
  const char* name;
};
constexpr StrategyName kStrategies[] = {{Strategy::Static, "static"},
                                        {Strategy::Rotation, "rotation"},
                                        {Strategy::Circular, "circular"},
                                        {Strategy::InfoGradient, "info_gradient"},
                                        {Strategy::InfoHorizon, "info_horizon"}};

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
  if (name == "holonomic") return BaseKind::Holonomic;
  if (name == "differential") return BaseKind::Differential;
  throw std::invalid_argument("unknown base kind '" + name + "' (expected holonomic or differential)");
}

std::string ControllerParams::validate() const {
  std::ostringstream bad;
  auto positive = [&](const char* name, double v) {
    if (!(v > 0.0)) bad << " " << name << "=" << v << " (must be > 0)";
  };
  auto nonNegative = [&](const char* name, double v) {
    if (!(v >= 0.0)) bad << " " << name << "=" << v << " (must be >= 0)";
  };
  try {
    parseStrategy(strategy);
  } catch (const std::invalid_argument& e) {
    bad << " " << e.what();
  }
  if (!(period > 0.0 && period <= 1.0)) bad << " period=" << period << " (expected 0..1 s)";
  positive("limits.max_linear_speed", limits.max_linear_speed);
  positive("limits.max_linear_accel", limits.max_linear_accel);
  positive("limits.max_yaw_rate", limits.max_yaw_rate);
  positive("limits.max_yaw_accel", limits.max_yaw_accel);
  positive("limits.max_base_yaw_rate", limits.max_base_yaw_rate);
  nonNegative("limits.neck_centering_gain", limits.neck_centering_gain);
  const std::string joints_err = validateJoints(joints);
  if (!joints_err.empty()) bad << " " << joints_err;
  positive("itd_noise_std", itd_noise_std);
  if (!(ukf_alpha > 0.0 && ukf_alpha <= 1.0)) bad << " ukf_alpha=" << ukf_alpha << " (expected 0..1)";
  if (!(2.0 + ukf_kappa > 0.0)) bad << " ukf_kappa=" << ukf_kappa << " (need n + kappa > 0, n = 2)";
  nonNegative("keep_out_radius", keep_out_radius);
  if (!(keep_out_min_weight >= 0.0 && keep_out_min_weight < 1.0))
    bad << " keep_out_min_weight=" << keep_out_min_weight << " (expected 0..1)";
  nonNegative("circular_facing_gain", circular_facing_gain);
  if (!(horizon_steps >= 1 && horizon_steps <= HorizonPlanner::kMaxSteps))
    bad << " horizon_steps=" << horizon_steps << " (expected 1.." << HorizonPlanner::kMaxSteps << ")";
  if (!(horizon_segments >= 1 && horizon_segments <= HorizonPlanner::kMaxSegments))
    bad << " horizon_segments=" << horizon_segments << " (expected 1.." << HorizonPlanner::kMaxSegments << ")";
  if (!(horizon_max_hypotheses >= 1 && horizon_max_hypotheses <= HorizonPlanner::kMaxHypotheses))
    bad << " horizon_max_hypotheses=" << horizon_max_hypotheses << " (expected 1.." << HorizonPlanner::kMaxHypotheses
        << ")";
  if (!(horizon_refine_iterations >= 0 && horizon_refine_iterations <= 10))
    bad << " horizon_refine_iterations=" << horizon_refine_iterations << " (expected 0..10)";
  positive("measurements_per_step", measurements_per_step);
  const std::string s = bad.str();
  return s.empty() ? s : "controller parameters:" + s;
}

}  // namespace binloc
