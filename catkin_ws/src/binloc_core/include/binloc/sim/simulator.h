#pragma once
// The closed-loop offline simulator (design.md section 6): the same library as the robot, faster
// than real time. Per filter step (one stage-1 window, 50 ms):
//   kinematics over the window (neck drive, base, odometry) under the command in force ->
//   renderer (the source heard by the true, moving head) -> the robot's chain of stages
//   (binloc/pipeline/stage_chain.h: stage 1, then stage 2 predicted to the odometry's head pose
//   at the window's centre and updated when active) ->
//   every controller.period: stage 3 on the posterior and the neck encoder -> new command.
// All randomness (source draw, signal, sensor noise, actuation and odometry noise) derives from
// one seed.
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "binloc/common/gaussian_mixture.h"
#include "binloc/control/controller.h"
#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/pipeline/stage_chain.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/sim/kinematics.h"
#include "binloc/sim/scenario.h"

namespace binloc {

/// One filter step: truth, posterior and command.
struct StepRecord {
  /// s, the window's centre: the filter step's time, whose head frame the posterior is in
  double t = 0.0;
  Pose2 head;                      ///< true head pose at t, world
  double neck = 0.0;               ///< rad, the yaw joint at t
  Eigen::Vector2d source_in_head;  ///< truth at t
  bool active = false;             ///< stage 1 declared the window active
  bool initialised = false;        ///< the filter has a posterior
  Gaussian2 estimate;              ///< moment-matched posterior, head frame
  Eigen::Vector2d estimate_world;  ///< its mean mapped to the world with the true head pose
  double entropy = 0.0;            ///< nats (NaN before initialisation)
  int hypotheses = 0;
  MotionCommand command;            ///< the command in force after this step
  double azimuth_error = 0.0;       ///< rad, |estimate - truth|; NaN before initialisation
  double range_error = 0.0;         ///< m, estimate range - true range; NaN before initialisation
  bool front_back_correct = false;  ///< estimate nearer the true azimuth than its mirror
};

struct Summary {
  std::string scenario, strategy;
  uint64_t seed = 0;
  double duration_s = 0.0;
  Eigen::Vector2d source_world = Eigen::Vector2d::Zero();
  double source_range = 0.0, source_azimuth = 0.0;  ///< from the initial head pose (m, rad)
  double final_azimuth_error_deg = 0.0;
  double final_range_error_m = 0.0;  ///< |estimate range - true range|
  double final_range_error_rel = 0.0;
  bool front_back_correct = false;
  double time_to_5deg_s = 0.0;  ///< from then on the azimuth error stays under 5 deg; NaN: never
  double final_entropy = 0.0;
  double loop_time_s = 0.0;      ///< wall time of run()'s loop
  double wall_time_s = NAN;      ///< whole run including set-up (HRTF load), set by the caller
  double realtime_factor = 0.0;  ///< simulated time / wall_time_s (or loop_time_s if unset)
  int steps = 0;
};

/// The summary as one line of JSON (NaN as null).
std::string summaryJson(const Summary& summary);

class Simulator {
 public:
  /// Builds the stages; throws std::runtime_error / std::invalid_argument with their messages
  /// (unknown strategy, unreadable HRTF or WAV, bad parameters).
  Simulator(const Scenario& scenario, const std::string& strategy, uint64_t seed);

  using StepCallback = std::function<void(const StepRecord&, const GmSrUkf&)>;
  /// Runs the whole scenario; `on_step` (optional) sees every filter step.
  Summary run(const StepCallback& on_step = {});

  double filterPeriod() const { return filter_period_; }
  const Eigen::Vector2d& sourceWorld() const { return source_world_; }

 private:
  Scenario scenario_;
  std::string strategy_;
  uint64_t seed_;
  std::mt19937_64 rng_;  // source draw, then actuation and odometry noise
  Eigen::Vector2d source_world_;
  HrtfSet hrtf_;
  StageChain chain_;
  std::unique_ptr<BinauralRenderer> renderer_;
  Controller controller_;
  JointDrives joints_;
  MobileBase base_;
  double filter_period_ = 0.0;
  int control_every_ = 1;
  std::vector<float> audio_;
};

}  // namespace binloc
