#pragma once
// binloc's parameter file (`--params FILE.yaml` of binloc_replay, `~params` of the robot's
// component): stage 1, stage 2 and the controller of stage 3, so that one file serves offline
// and on the robot (the replay has no controller: it only checks that section).
#include <string>

#include "binloc/control/controller_params.h"
#include "binloc/filter/filter_params.h"
#include "binloc/likelihood/params.h"

namespace binloc {

struct PipelineParams {
  LikelihoodParams likelihood;
  FilterParams filter;
  ControllerParams controller;
};

/// Reads the `likelihood`, `filter` and `controller` sections of a parameter file (other
/// top-level keys are errors); absent keys keep their defaults. Throws std::runtime_error
/// "PATH: ..." naming the problem, the key, its bounds and unit.
PipelineParams pipelineParamsFromYaml(const std::string& path);

}  // namespace binloc
