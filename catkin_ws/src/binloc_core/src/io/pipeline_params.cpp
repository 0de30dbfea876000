#include "binloc/io/pipeline_params.h"

#include <stdexcept>

#include "binloc/control/controller_params_yaml.h"
#include "binloc/io/yaml_params.h"

namespace binloc {

PipelineParams pipelineParamsFromYaml(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  PipelineParams p;
  if (!root || root.IsNull()) return p;  // an empty file: all defaults
  try {
    rejectUnknownKeys(root, "top level", {"likelihood", "filter", "controller"});
    readParams(root["likelihood"], LikelihoodParams::table(), p.likelihood);
    readParams(root["filter"], FilterParams::table(), p.filter);
    p.controller = controllerParamsFromYaml(root["controller"]);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return p;
}

}  // namespace binloc
