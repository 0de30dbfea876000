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
  const bool map = section && section.IsMap();
  if (map && section["itd"])
    throw std::runtime_error(
        "parameter 'controller.itd': the ITD model is now fitted to the HRTF file that is "
        "loaded; remove the section");
  // The joints are a list of structs, read here; every other key is the table's.
  YAML::Node rest = section;
  if (map && section["joints"]) {
    p.joints = jointsFromYaml(section["joints"]);
    rest = YAML::Clone(section);
    rest.remove("joints");
  }
  readParams(rest, ControllerParams::table(), p);
  return p;
}

}  // namespace binloc
