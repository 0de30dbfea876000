#include "binloc/sim/scenario.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "binloc/control/controller_params_yaml.h"
#include "binloc/io/yaml_params.h"

namespace binloc {
namespace {

bool has(const YAML::Node& n, const char* key) { return n && n.IsMap() && n[key]; }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what);
}

void readSource(const YAML::Node& n, SourceSpec& s) {
  rejectUnknownKeys(n, "source", {"position", "random"});
  require(!(has(n, "position") && has(n, "random")), "source: give either 'position' or 'random', not both");
  if (has(n, "position")) {
    std::vector<double> xy;
    readOptional(n, "position", xy);
    require(xy.size() == 2, "source.position: expected [x, y] in metres");
    s.random = false;
    s.position = {xy[0], xy[1]};
  }
  if (has(n, "random")) {
    const YAML::Node r = n["random"];
    rejectUnknownKeys(r, "source.random", {"range_min", "range_max", "azimuth_min_deg", "azimuth_max_deg"});
    readOptional(r, "range_min", s.range_min);
    readOptional(r, "range_max", s.range_max);
    double lo = rad2deg(s.azimuth_min), hi = rad2deg(s.azimuth_max);
    readOptional(r, "azimuth_min_deg", lo);
    readOptional(r, "azimuth_max_deg", hi);
    s.azimuth_min = deg2rad(lo);
    s.azimuth_max = deg2rad(hi);
    s.random = true;
  }
  require(s.range_min > 0.0 && s.range_max >= s.range_min, "source.random: need 0 < range_min <= range_max (metres)");
  require(s.azimuth_max >= s.azimuth_min, "source.random: need azimuth_min_deg <= azimuth_max_deg");
}

void readSignal(const YAML::Node& n, SignalSpec& s, const std::filesystem::path& dir) {
  rejectUnknownKeys(n, "signal", {"type", "centre_hz", "bandwidth_hz", "path", "intermittency"});
  std::string type = "band_noise";
  readOptional(n, "type", type);
  if (type == "band_noise")
    s.kind = SignalKind::kBandNoise;
  else if (type == "white_noise")
    s.kind = SignalKind::kWhiteNoise;
  else if (type == "wav")
    s.kind = SignalKind::kWav;
  else
    throw std::runtime_error("signal.type: '" + type + "' is not band_noise, white_noise or wav");
  readOptional(n, "centre_hz", s.centre_hz);
  readOptional(n, "bandwidth_hz", s.bandwidth_hz);
  readOptional(n, "path", s.wav_path);
  if (s.kind == SignalKind::kWav) {
    require(!s.wav_path.empty(), "signal.path: a wav signal needs the file's path");
    if (std::filesystem::path(s.wav_path).is_relative()) s.wav_path = (dir / s.wav_path).string();
  }
  require(s.centre_hz > 0.0 && s.bandwidth_hz > 0.0 && s.bandwidth_hz < 2.0 * s.centre_hz,
          "signal: need centre_hz > 0 and 0 < bandwidth_hz < 2 centre_hz");
  if (has(n, "intermittency")) {
    const YAML::Node i = n["intermittency"];
    rejectUnknownKeys(i, "signal.intermittency", {"period_s", "duty"});
    readOptional(i, "period_s", s.intermittency_period_s);
    readOptional(i, "duty", s.intermittency_duty);
    require(s.intermittency_period_s > 0.0, "signal.intermittency.period_s must be > 0");
    require(s.intermittency_duty > 0.0 && s.intermittency_duty <= 1.0, "signal.intermittency.duty must be in (0, 1]");
  }
}

void readKinematics(const YAML::Node& n, KinematicsSpec& k) {
  rejectUnknownKeys(
      n, "kinematics",
      {"base", "neck_time_constant_s", "actuation_noise", "odometry_translation_std", "odometry_rotation_std"});
  std::string base = k.differential ? "differential" : "holonomic";
  readOptional(n, "base", base);
  try {
    k.differential = parseBaseKind(base) == BaseKind::kDifferential;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("kinematics.base: ") + e.what());
  }
  readOptional(n, "neck_time_constant_s", k.neck_time_constant_s);
  readOptional(n, "actuation_noise", k.actuation_noise);
  readOptional(n, "odometry_translation_std", k.odometry_translation_std);
  readOptional(n, "odometry_rotation_std", k.odometry_rotation_std);
  require(k.neck_time_constant_s >= 0.0, "kinematics.neck_time_constant_s must be >= 0");
  require(k.actuation_noise >= 0.0 && k.actuation_noise < 0.5, "kinematics.actuation_noise must be in [0, 0.5)");
  require(k.odometry_translation_std >= 0.0 && k.odometry_rotation_std >= 0.0,
          "kinematics.odometry_*_std must be >= 0");
}

Scenario parse(const YAML::Node& root, const std::filesystem::path& path) {
  Scenario s;
  s.name = path.stem().string();
  rejectUnknownKeys(root, "scenario",
                    {"duration_s", "sample_rate", "hrtf", "source", "signal", "snr_db", "initial_pose", "kinematics",
                     "limits", "joints", "likelihood", "filter", "controller"});
  readRequired(root, "duration_s", s.duration_s);
  require(s.duration_s > 0.0 && s.duration_s <= 3600.0, "duration_s must be in (0, 3600] s");
  readOptional(root, "sample_rate", s.sample_rate);
  require(s.sample_rate >= 8000.0 && s.sample_rate <= 192000.0, "sample_rate must be in [8000, 192000] Hz");
  if (has(root, "hrtf")) {
    const YAML::Node h = root["hrtf"];
    rejectUnknownKeys(h, "hrtf", {"path", "grid_step_deg"});
    readOptional(h, "path", s.hrtf_path);
    readOptional(h, "grid_step_deg", s.hrtf_grid_step_deg);
  }
  if (has(root, "source")) readSource(root["source"], s.source);
  if (has(root, "signal")) readSignal(root["signal"], s.signal, path.parent_path());
  readOptional(root, "snr_db", s.snr_db);
  if (has(root, "initial_pose")) {
    const YAML::Node p = root["initial_pose"];
    rejectUnknownKeys(p, "initial_pose", {"x", "y", "yaw_deg", "neck_deg"});
    readOptional(p, "x", s.initial_base.x);
    readOptional(p, "y", s.initial_base.y);
    double yaw = rad2deg(s.initial_base.yaw), neck = rad2deg(s.initial_neck);
    readOptional(p, "yaw_deg", yaw);
    readOptional(p, "neck_deg", neck);
    s.initial_base.yaw = wrapAngle(deg2rad(yaw));
    s.initial_neck = deg2rad(neck);
  }
  if (has(root, "kinematics")) readKinematics(root["kinematics"], s.kinematics);
  if (has(root, "likelihood")) readParams(root["likelihood"], LikelihoodParams::table(), s.likelihood);
  if (has(root, "filter")) readParams(root["filter"], FilterParams::table(), s.filter);
  // The robot's limits and joints bind both the controller and the simulated drives: top-level
  // sections.
  YAML::Node controller = has(root, "controller") ? YAML::Clone(root["controller"]) : YAML::Node(YAML::NodeType::Map);
  require(!has(controller, "limits"), "controller.limits: put the limits in the top-level 'limits' section");
  require(!has(controller, "joints"), "controller.joints: put the joints in the top-level 'joints' section");
  if (has(root, "limits")) controller["limits"] = root["limits"];
  if (has(root, "joints")) controller["joints"] = root["joints"];
  controller["base"] = s.kinematics.differential ? "differential" : "holonomic";
  s.controller = controllerParamsFromYaml(controller, s.controller);
  const JointSpec& neck = s.controller.joints[yawJoint(s.controller.joints)];
  require(s.initial_neck >= neck.min && s.initial_neck <= neck.max,
          "initial_pose.neck_deg is outside the yaw joint's limits (joints: min..max)");
  return s;
}

}  // namespace

Scenario loadScenario(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);  // names the file itself
  try {
    return parse(root, std::filesystem::path(path));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

Eigen::Vector2d sourcePosition(const Scenario& scenario, std::mt19937_64& rng) {
  const SourceSpec& s = scenario.source;
  if (!s.random) return s.position;
  std::uniform_real_distribution<double> azimuth(s.azimuth_min, s.azimuth_max), range(s.range_min, s.range_max);
  const double a = azimuth(rng), r = range(rng);
  const Pose2 head = scenario.initial_base.compose(Pose2{0, 0, scenario.initial_neck});
  return head.transform(r * Eigen::Vector2d(std::cos(a), std::sin(a)));
}

}  // namespace binloc
