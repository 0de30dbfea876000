#pragma once
// The stage-3 motion controller (seed paper section 3; design.md section 3): once per control
// period, from the GMsrUKF posterior and the head's joint state, a base twist and a velocity for
// each joint of the head (params.joints): the yaw joint turns the head, the others hold still.
// Strategies, selectable at run time: static, rotation, circular, info_gradient (the paper:
// ascend the gradient at u = 0 of the predicted ITD variance F), info_horizon (see
// horizon_planner.h). Every strategy's desired head velocity goes through the same shaping:
// feasibility (differential base), speed and acceleration limits, keep-out, neck/base split.
// step() does not allocate (real-time control task at 10 Hz).
#include <Eigen/Core>

#include "binloc/common/gaussian_mixture.h"
#include "binloc/control/command_shaping.h"
#include "binloc/control/controller_params.h"
#include "binloc/control/horizon_planner.h"
#include "binloc/control/itd_model.h"
#include "binloc/filter/sqrt_ukf.h"

namespace binloc {

/// What the last step computed, for logs and diagnostics.
struct ControlDiagnostics {
  double predicted_itd_variance = 0.0;                 ///< F(0), s^2 (info_gradient)
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();  ///< dF/du at 0 (info_gradient)
  HeadVelocity desired;                                ///< the strategy's wish, before shaping
  HeadVelocity commanded;                              ///< the head velocity the command produces
  double horizon_cost = 0.0;                           ///< info_horizon: expected 0.5 ln det after N steps
  int horizon_evaluations = 0;
};

class Controller {
 public:
  /// `model`: the ITD model of the head that is loaded (fitItdModel of stage 1's HrtfSet).
  /// Throws std::invalid_argument with params.validate()'s message, or for an unknown strategy.
  Controller(const ControllerParams& params, const ItdModel& model);

  /// Switches strategy by name (throws std::invalid_argument on an unknown name, keeping the
  /// current one); resets the command history.
  void setStrategy(const std::string& name);
  Strategy strategy() const { return strategy_; }
  const ControllerParams& params() const { return params_; }

  /// One control period. `posterior`: the filter's hypotheses (may be empty before
  /// initialisation: then only `rotation` moves); `joints`: the measured joint state, looked up
  /// by name (a joint it lacks is at 0, as before its first measurement). The command lists
  /// params().joints in order.
  MotionCommand step(const Mixture& posterior, const JointArray& joints);
  const ControlDiagnostics& diagnostics() const { return diagnostics_; }
  /// Forgets the previous command (acceleration limits start from rest) and the planner's plan.
  void reset();

 private:
  HeadVelocity desiredVelocity(const Mixture& posterior, double neck_angle);

  ControllerParams params_;
  Strategy strategy_;
  ItdModel model_;
  UnscentedWeights weights_;
  HorizonPlanner planner_;
  std::size_t yaw_;            // the yaw joint's index in params_.joints and in the command
  JointArray command_joints_;  // the command's joints, velocities 0
  HeadVelocity previous_;
  ControlDiagnostics diagnostics_;
};

/// The single Gaussian the controller reasons on: moment-matched or most probable hypothesis.
/// The mixture must not be empty.
Gaussian2 controlBelief(const Mixture& posterior, bool use_most_probable);

}  // namespace binloc
