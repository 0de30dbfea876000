#include "binloc/control/controller_params_yaml.h"

#include <stdexcept>

#include "binloc/io/yaml_params.h"

namespace binloc {

std::vector<JointSpec> jointsFromYaml(const YAML::Node& list) {
  if (!list.IsSequence())
    throw std::runtime_error("parameter 'controller.joints' must be a list of {name, axis, min, max, max_speed}");
  std::vector<JointSpec> joints;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node j = list[i];
    const std::string where = "controller.joints[" + std::to_string(i) + "]";
    rejectUnknownKeys(j, where, {"name", "axis", "min", "max", "max_speed"});
    JointSpec spec;
    std::string axis = jointAxisName(spec.axis);
    readOptional(j, "name", spec.name);
    readOptional(j, "axis", axis);
    readOptional(j, "min", spec.min);
    readOptional(j, "max", spec.max);
    readOptional(j, "max_speed", spec.max_speed);
    try {
      spec.axis = parseJointAxis(axis);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("parameter '" + where + ".axis': " + e.what());
    }
    joints.push_back(spec);
  }
  return joints;
}

ControllerParams controllerParamsFromYaml(const YAML::Node& section, ControllerParams p) {
  if (section && section.IsMap() && section["itd"])
    throw std::runtime_error("parameter 'controller.itd': the ITD model is now fitted to the HRTF file that is "
                             "loaded; remove the section");
  rejectUnknownKeys(section, "controller",
                    {"strategy", "period", "base", "limits", "joints", "use_most_probable", "itd_noise_std", "ukf_alpha",
                     "ukf_beta", "ukf_kappa", "keep_out_radius", "keep_out_min_weight", "rotation_rate",
                     "circular_speed", "circular_facing_gain", "horizon_steps", "horizon_segments",
                     "horizon_max_hypotheses", "horizon_refine_iterations", "measurements_per_step"});
  readOptional(section, "strategy", p.strategy);
  readOptional(section, "period", p.period);
  if (section && section.IsMap() && section["base"]) {
    std::string base;
    readOptional(section, "base", base);
    try {
      p.base = parseBaseKind(base);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("parameter 'base': ") + e.what());
    }
  }
  if (section && section.IsMap() && section["limits"]) {
    const YAML::Node l = section["limits"];
    rejectUnknownKeys(l, "controller.limits",
                      {"max_linear_speed", "max_linear_accel", "max_yaw_rate", "max_yaw_accel", "max_base_yaw_rate",
                       "neck_centering_gain"});
    readOptional(l, "max_linear_speed", p.limits.max_linear_speed);
    readOptional(l, "max_linear_accel", p.limits.max_linear_accel);
    readOptional(l, "max_yaw_rate", p.limits.max_yaw_rate);
    readOptional(l, "max_yaw_accel", p.limits.max_yaw_accel);
    readOptional(l, "max_base_yaw_rate", p.limits.max_base_yaw_rate);
    readOptional(l, "neck_centering_gain", p.limits.neck_centering_gain);
  }
  if (section && section.IsMap() && section["joints"]) p.joints = jointsFromYaml(section["joints"]);
  readOptional(section, "use_most_probable", p.use_most_probable);
  readOptional(section, "itd_noise_std", p.itd_noise_std);
  readOptional(section, "ukf_alpha", p.ukf_alpha);
  readOptional(section, "ukf_beta", p.ukf_beta);
  readOptional(section, "ukf_kappa", p.ukf_kappa);
  readOptional(section, "keep_out_radius", p.keep_out_radius);
  readOptional(section, "keep_out_min_weight", p.keep_out_min_weight);
  readOptional(section, "rotation_rate", p.rotation_rate);
  readOptional(section, "circular_speed", p.circular_speed);
  readOptional(section, "circular_facing_gain", p.circular_facing_gain);
  readOptional(section, "horizon_steps", p.horizon_steps);
  readOptional(section, "horizon_segments", p.horizon_segments);
  readOptional(section, "horizon_max_hypotheses", p.horizon_max_hypotheses);
  readOptional(section, "horizon_refine_iterations", p.horizon_refine_iterations);
  readOptional(section, "measurements_per_step", p.measurements_per_step);
  const std::string problem = p.validate();
  if (!problem.empty()) throw std::runtime_error(problem);
  return p;
}

}  // namespace binloc
