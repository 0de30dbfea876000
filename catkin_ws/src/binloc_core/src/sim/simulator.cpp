#include "binloc/sim/simulator.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "binloc/control/itd_fit.h"
#include "binloc/io/resample.h"
#include "binloc/io/wav.h"

namespace binloc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Independent random stream `stream` of a run's seed.
uint64_t derivedSeed(uint64_t seed, uint32_t stream) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), stream};
  uint32_t out[2];
  seq.generate(out, out + 2);
  return (static_cast<uint64_t>(out[0]) << 32) | out[1];
}

std::unique_ptr<SignalSource> makeSignal(const SignalSpec& spec, double fs, uint64_t seed) {
  std::unique_ptr<SignalSource> s;
  switch (spec.kind) {
    case SignalKind::kBandNoise:
      s = std::make_unique<BandNoiseSource>(fs, spec.centre_hz, spec.bandwidth_hz, seed);
      break;
    case SignalKind::kWhiteNoise:
      s = std::make_unique<WhiteNoiseSource>(fs, seed);
      break;
    case SignalKind::kWav:
      s = std::make_unique<WavSource>(resample(readWav(spec.wav_path), fs), fs);
      break;
  }
  if (spec.intermittency_period_s > 0.0)
    s = std::make_unique<IntermittentSource>(std::move(s), fs, spec.intermittency_period_s, spec.intermittency_duty);
  return s;
}

ControllerParams withStrategy(ControllerParams p, const std::string& strategy) {
  parseStrategy(strategy);  // throws std::invalid_argument naming the valid ones
  p.strategy = strategy;
  return p;
}

/// The head's joints at the start: the yaw joint at the scenario's neck angle, the others at 0.
JointArray initialJoints(const Scenario& s) {
  JointArray joints = jointArrayOf(s.controller.joints);
  joints.position[yawJoint(s.controller.joints)] = s.initial_neck;
  return joints;
}

}  // namespace

std::string summaryJson(const Summary& s) {
  // In the order a reader expects; a non-finite number is written as null (nlohmann's rule).
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["strategy"] = s.strategy;
  j["seed"] = s.seed;
  j["duration_s"] = s.duration_s;
  j["source_range_m"] = s.source_range;
  j["source_azimuth_deg"] = rad2deg(s.source_azimuth);
  j["final_azimuth_error_deg"] = s.final_azimuth_error_deg;
  j["final_range_error_m"] = s.final_range_error_m;
  j["final_range_error_rel"] = s.final_range_error_rel;
  j["front_back_correct"] = s.front_back_correct;
  j["time_to_5deg_s"] = s.time_to_5deg_s;
  j["final_entropy"] = s.final_entropy;
  j["wall_time_s"] = s.wall_time_s;
  j["loop_time_s"] = s.loop_time_s;
  j["realtime_factor"] = s.realtime_factor;
  return j.dump();
}

Simulator::Simulator(const Scenario& scenario, const std::string& strategy, uint64_t seed)
    : scenario_(scenario),
      strategy_(strategy),
      seed_(seed),
      rng_(derivedSeed(seed, 0)),
      source_world_(sourcePosition(scenario, rng_)),
      hrtf_(HrtfSet::load(scenario.hrtf_path, scenario.hrtf_grid_step_deg, scenario.sample_rate)),
      chain_(hrtf_, scenario.likelihood, scenario.filter),
      controller_(
          withStrategy(scenario.controller, strategy),
          ItdModel(fitItdModel(hrtf_, scenario.likelihood.band_low_hz, scenario.likelihood.band_high_hz).params)),
      joints_(scenario.controller.joints, initialJoints(scenario), scenario.kinematics.neck_time_constant_s),
      base_(scenario.initial_base, scenario.kinematics, rng_) {
  RendererParams rp;
  rp.snr_db = scenario.snr_db;
  rp.noise_seed = derivedSeed(seed, 2);
  renderer_ = std::make_unique<BinauralRenderer>(
      hrtf_, scenario.sample_rate, makeSignal(scenario.signal, scenario.sample_rate, derivedSeed(seed, 1)), rp);
  filter_period_ = chain_.windowPeriod();
  control_every_ = static_cast<int>(std::lround(scenario.controller.period / filter_period_));
  if (control_every_ < 1 || std::abs(control_every_ * filter_period_ - scenario.controller.period) > 1e-3)
    throw std::invalid_argument("controller.period (" + std::to_string(scenario.controller.period) +
                                " s) must be a multiple of the likelihood window (" + std::to_string(filter_period_) +
                                " s)");
  audio_.resize(2 * chain_.windowFrames());
}

Summary Simulator::run(const StepCallback& on_step) {
  const auto t0 = std::chrono::steady_clock::now();
  const size_t frames = chain_.windowFrames();
  const int steps = static_cast<int>(std::floor(scenario_.duration_s / filter_period_ + 1e-9));
  // Kinematics integration within a window; an even count, so that the window's centre, where
  // the chain takes the head pose, is a substep boundary.
  constexpr int kSubsteps = 6;

  Summary sum;
  sum.scenario = scenario_.name;
  sum.strategy = strategy_;
  sum.seed = seed_;
  sum.duration_s = steps * filter_period_;
  sum.source_world = source_world_;
  // The head pose from the joint chain on the (true or odometric) base pose.
  auto headOf = [this](const Pose2& base) {
    return headFromJoints(base, scenario_.controller.joints, joints_.state());
  };
  const std::size_t yaw = yawJoint(scenario_.controller.joints);
  const Eigen::Vector2d first = headOf(base_.pose()).inverseTransform(source_world_);
  sum.source_range = first.norm();
  sum.source_azimuth = std::atan2(first.y(), first.x());

  MotionCommand command;
  StepRecord rec;
  double last_bad = 0.0;
  for (int k = 0; k < steps; ++k) {
    const Pose2 head0 = headOf(base_.pose());
    Pose2 head_centre, odom_centre;
    double neck_centre = 0.0;
    for (int i = 0; i < kSubsteps; ++i) {
      joints_.step(command.joints, filter_period_ / kSubsteps);
      base_.step(command, filter_period_ / kSubsteps);
      if (2 * (i + 1) == kSubsteps) {
        neck_centre = joints_.state().position[yaw];
        head_centre = headOf(base_.pose());
        odom_centre = headOf(base_.odometry());  // joint encoders: exact
      }
    }
    const Pose2 head1 = headOf(base_.pose());

    renderer_->render(head0.inverseTransform(source_world_), head1.inverseTransform(source_world_), audio_.data(),
                      frames);
    rec.t = (k + 0.5) * filter_period_;
    const WindowResult& w = chain_.step(audio_.data(), rec.t, odom_centre);
    if ((k + 1) % control_every_ == 0) command = controller_.step(chain_.hypotheses(), joints_.state());

    // The posterior is in the head frame of the window's centre: the truth it is scored
    // against is taken there too.
    rec.head = head_centre;
    rec.neck = neck_centre;
    rec.source_in_head = head_centre.inverseTransform(source_world_);
    rec.active = w.active;
    rec.initialised = chain_.initialised();
    rec.command = command;
    rec.hypotheses = static_cast<int>(chain_.hypotheses().size());
    if (rec.initialised) {
      rec.estimate = chain_.estimate();
      rec.entropy = chain_.entropy();
      rec.estimate_world = head_centre.transform(rec.estimate.mean);
      const double est_az = std::atan2(rec.estimate.mean.y(), rec.estimate.mean.x());
      const double true_az = std::atan2(rec.source_in_head.y(), rec.source_in_head.x());
      rec.azimuth_error = std::abs(angleDiff(est_az, true_az));
      rec.range_error = rec.estimate.mean.norm() - rec.source_in_head.norm();
      rec.front_back_correct = rec.azimuth_error < std::abs(angleDiff(est_az, frontBackMirror(true_az)));
    } else {
      rec.entropy = rec.azimuth_error = rec.range_error = kNaN;
      rec.front_back_correct = false;
    }
    if (!(rec.azimuth_error < deg2rad(5.0))) last_bad = rec.t;
    if (on_step) on_step(rec, chain_.filter());
  }

  sum.steps = steps;
  sum.final_azimuth_error_deg = rad2deg(rec.azimuth_error);
  sum.final_range_error_m = std::abs(rec.range_error);
  sum.final_range_error_rel = std::abs(rec.range_error) / rec.source_in_head.norm();
  sum.front_back_correct = rec.front_back_correct;
  sum.time_to_5deg_s = last_bad >= rec.t ? kNaN : last_bad;
  sum.final_entropy = rec.entropy;
  sum.loop_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.realtime_factor = sum.duration_s / sum.loop_time_s;
  return sum;
}

}  // namespace binloc
