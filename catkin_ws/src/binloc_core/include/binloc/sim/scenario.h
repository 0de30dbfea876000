#pragma once
// A closed-loop simulation scenario (the `binloc_sim --scenario FILE.yaml` file): where the
// source is, what it emits, how the robot starts and moves, and the parameters of the three
// stages. Every key is optional except duration_s; see scenarios/*.yaml for annotated examples.
#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Core>

#include "binloc/common/pose2.h"
#include "binloc/control/controller_params.h"
#include "binloc/filter/filter_params.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/likelihood/params.h"

namespace binloc {

/// The source position: fixed in the world, or drawn per seed (azimuth uniform in
/// [azimuth_min, azimuth_max) and range uniform in [range_min, range_max], both relative to the
/// initial head pose).
struct SourceSpec {
  bool random = true;
  Eigen::Vector2d position = {2.0, 0.0};  ///< world, m (random = false)
  double range_min = 1.0, range_max = 3.0;
  double azimuth_min = -kPi, azimuth_max = kPi;
};

enum class SignalKind { kBandNoise, kWhiteNoise, kWav };

struct SignalSpec {
  SignalKind kind = SignalKind::kBandNoise;
  double centre_hz = 1000.0, bandwidth_hz = 1000.0;  ///< band noise (the paper's source)
  std::string wav_path;                              ///< kind = Wav
  double intermittency_period_s = 0.0;               ///< 0: always on
  double intermittency_duty = 1.0;                   ///< fraction of the period the source is on
};

/// The robot's actuators and sensors beyond the controller's own limits.
struct KinematicsSpec {
  bool differential = false;           ///< base kind (the controller's `base` follows it)
  double neck_time_constant_s = 0.05;  ///< first-order velocity loop of the neck drive
  double actuation_noise = 0.02;       ///< relative std of the base's executed velocities
  /// Odometry error, as a random walk: std per sqrt(metre) travelled and per sqrt(radian) turned.
  /// The filter's process noise should cover it (filter.odometry_*_variance = std^2).
  double odometry_translation_std = 0.0158;
  double odometry_rotation_std = 0.0158;
};

struct Scenario {
  std::string name;  ///< the file's stem, for reports
  double duration_s = 20.0;
  /// Audio rate of the simulation; the HRIRs are resampled to it. 16 kHz holds the paper's
  /// 0.5-1.5 kHz band with room to spare and renders 2.8 times fewer samples than 44.1 kHz.
  double sample_rate = 16000.0;
  std::string hrtf_path = kDefaultSofaPath;
  double hrtf_grid_step_deg = 1.0;
  SourceSpec source;
  SignalSpec signal;
  double snr_db = 20.0;
  Pose2 initial_base;         ///< world
  double initial_neck = 0.0;  ///< rad, the yaw joint (the other joints start at 0)
  KinematicsSpec kinematics;
  LikelihoodParams likelihood;
  FilterParams filter;
  ControllerParams controller;
};

/// Reads and validates a scenario file. Throws std::runtime_error "PATH: <what is wrong>"
/// naming the key, for a missing file, bad YAML, an unknown key or an invalid value.
Scenario loadScenario(const std::string& path);

/// The source position in the world for a seed (the scenario's fixed one, or the draw).
Eigen::Vector2d sourcePosition(const Scenario& scenario, std::mt19937_64& rng);

}  // namespace binloc
