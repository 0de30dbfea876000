#include "binloc/control/controller.h"

#include <cmath>
#include <stdexcept>

#include "binloc/control/predicted_variance.h"

namespace binloc {
namespace {

const ControllerParams& validated(const ControllerParams& params) {
  const std::string err = params.validate();
  if (!err.empty()) throw std::invalid_argument(err);
  return params;
}

}  // namespace

Gaussian2 controlBelief(const Mixture& posterior, bool use_most_probable) {
  if (use_most_probable) return posterior[mostProbable(posterior)].gaussian;
  return momentMatch(posterior);
}

Controller::Controller(const ControllerParams& params, const ItdModel& model)
    : params_(validated(params)),
      strategy_(parseStrategy(params.strategy)),
      model_(model),
      weights_(UnscentedWeights::make(params.ukf_alpha, params.ukf_beta, params.ukf_kappa)),
      planner_(model_, params_),
      yaw_(yawJoint(params_.joints)),
      command_joints_(jointArrayOf(params_.joints)) {}

void Controller::setStrategy(const std::string& name) {
  strategy_ = parseStrategy(name);
  params_.strategy = name;
  reset();
}

void Controller::reset() {
  previous_ = HeadVelocity{};
  planner_.reset();
  diagnostics_ = ControlDiagnostics{};
}

HeadVelocity Controller::desiredVelocity(const Mixture& posterior, double neck_angle) {
  HeadVelocity v;
  if (strategy_ == Strategy::kStatic) return v;
  if (strategy_ == Strategy::kRotation) {
    v.yaw_rate = params_.rotation_rate;
    return v;
  }
  if (posterior.empty()) return v;  // nothing to reason on before the filter initialises
  switch (strategy_) {
    case Strategy::kCircular: {
      // Tangential velocity around the estimate, and the yaw rate that keeps its bearing
      // (bearing rate = -v/|s| - yaw rate), plus a term turning the head towards it.
      const Eigen::Vector2d s = controlBelief(posterior, params_.use_most_probable).mean;
      const double d = s.norm();
      if (!(d > 1e-6)) return v;
      v.linear = params_.circular_speed * Eigen::Vector2d(-s.y(), s.x()) / d;
      v.yaw_rate = -params_.circular_speed / d + params_.circular_facing_gain * std::atan2(s.y(), s.x());
      return v;
    }
    case Strategy::kInfoGradient: {
      const PredictedItdVariance f(model_, controlBelief(posterior, params_.use_most_probable),
                                   params_.itd_noise_std * params_.itd_noise_std, weights_);
      diagnostics_.predicted_itd_variance = f.value(Eigen::Vector3d::Zero());
      diagnostics_.gradient = f.gradientAtZero();
      return ascentVelocity(diagnostics_.gradient, params_.limits, params_.base, neck_angle);
    }
    case Strategy::kInfoHorizon: {
      v = planner_.plan(posterior, neck_angle, previous_);
      diagnostics_.horizon_cost = planner_.lastCost();
      diagnostics_.horizon_evaluations = planner_.lastEvaluations();
      return v;
    }
    default:
      return v;
  }
}

MotionCommand Controller::step(const Mixture& posterior, const JointArray& joints) {
  const int measured = joints.find(command_joints_.nameOf(yaw_));
  const double neck_angle = measured >= 0 ? joints.position[measured] : 0.0;
  diagnostics_.desired = projectFeasible(desiredVelocity(posterior, neck_angle), params_.base, neck_angle);
  HeadVelocity v = limitVelocity(diagnostics_.desired, previous_, params_.limits, params_.period);
  v = applyKeepOut(v, posterior, params_.keep_out_radius, params_.keep_out_min_weight, params_.limits, params_.period);
  const BaseAndNeck split =
      splitRotation(v, neck_angle, params_.joints[yaw_], params_.limits, params_.base, params_.period);
  previous_ = headVelocityOf(split, neck_angle);
  diagnostics_.commanded = previous_;
  MotionCommand cmd;
  cmd.base_vx = split.base_vx;
  cmd.base_vy = split.base_vy;
  cmd.base_wz = split.base_wz;
  cmd.joints = command_joints_;
  cmd.joints.velocity[yaw_] = split.neck_velocity;
  return cmd;
}

}  // namespace binloc
