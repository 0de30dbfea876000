#pragma once
// Parameters of the stage-3 controller (design.md section 3). Velocities are of the head in its
// own frame unless named base or neck; SI units.
#include <string>
#include <vector>

#include "binloc/common/joints.h"
#include "binloc/common/param_table.h"

namespace binloc {

/// Motion strategies, selectable at run time by name.
enum class Strategy { kStatic, kRotation, kCircular, kInfoGradient, kInfoHorizon };

/// "static", "rotation", "circular", "info_gradient", "info_horizon". Throws
/// std::invalid_argument naming the unknown name and the valid ones.
Strategy parseStrategy(const std::string& name);
const char* strategyName(Strategy strategy);

enum class BaseKind { kHolonomic, kDifferential };
/// "holonomic" or "differential"; throws std::invalid_argument otherwise.
BaseKind parseBaseKind(const std::string& name);

struct MotionLimits {
  double max_linear_speed = 0.3;   ///< m/s, norm of the head's translational velocity
  double max_linear_accel = 0.5;   ///< m/s^2
  double max_yaw_rate = 1.0;       ///< rad/s, head (neck + base) yaw rate
  double max_yaw_accel = 2.0;      ///< rad/s^2, head yaw
  double max_base_yaw_rate = 0.8;  ///< rad/s
  /// 1/s: the base turns to bring the neck (the yaw joint) back to 0 at this rate, without
  /// changing the head's yaw rate, so that the neck keeps room to move both ways.
  double neck_centering_gain = 0.5;

  /// The `limits` map of the `controller` section.
  static const ParamTable<MotionLimits>& table();
};

struct ControllerParams {
  std::string strategy = "info_gradient";
  double period = 0.1;  ///< s, control period (10 Hz)
  BaseKind base = BaseKind::kHolonomic;
  MotionLimits limits;
  /// The head's joints with their axes and limits (joints.h). The controller turns the head with
  /// the yaw joint and commands every other joint to hold still (velocity 0): the filter's
  /// model is the horizontal plane. Default: one yaw joint `neck_joint`, +-2 rad, 1 rad/s.
  std::vector<JointSpec> joints{JointSpec{}};

  /// Belief for info_gradient, circular and the keep-out: false = moment-matched Gaussian of
  /// the mixture, true = its most probable hypothesis.
  bool use_most_probable = false;
  /// s: standard deviation of the exploration measurement noise v (R = std^2). About 3 deg of
  /// azimuth at the boresight (dITD/dtheta = 11 us/deg for KEMAR at 1 kHz).
  double itd_noise_std = 30e-6;
  double ukf_alpha = 1.0, ukf_beta = 0.0, ukf_kappa = 1.0;  ///< unscented transform of F

  /// m: never drive the head closer than this to the mean of a hypothesis heavier than
  /// keep_out_min_weight (normalised).
  double keep_out_radius = 0.5;
  double keep_out_min_weight = 0.02;

  double rotation_rate = 0.5;         ///< rad/s, strategy `rotation`
  double circular_speed = 0.2;        ///< m/s, strategy `circular` (tangential)
  double circular_facing_gain = 1.0;  ///< 1/s: turns the head towards the estimate while circling

  // Strategy `info_horizon`: receding-horizon search over piecewise-constant head velocities.
  int horizon_steps = 10;              ///< control periods looked ahead
  int horizon_segments = 2;            ///< constant-velocity pieces of the plan (1 or 2)
  int horizon_max_hypotheses = 6;      ///< heaviest hypotheses simulated (at most 8)
  int horizon_refine_iterations = 3;   ///< coordinate-descent sweeps after the grid search
  double measurements_per_step = 2.0;  ///< filter updates per control period (20 Hz / 10 Hz)

  /// Empty when valid, otherwise one line naming every bad parameter and its accepted range.
  std::string validate() const;
  /// The `controller` section of a parameter file; `limits` and `itd` are nested maps.
  static const ParamTable<ControllerParams>& table();
};

}  // namespace binloc
