#pragma once
// ControllerParams from a YAML map (the `controller` section of a params or scenario file):
// the keys are ControllerParams::table()'s (the motion limits in a nested `limits` map), and the
// head's joints in a `joints` list. The ITD model has no keys: it is fitted to the HRTF file
// (itd_fit.h).
#include <vector>

#include "binloc/control/controller_params.h"

namespace YAML {
class Node;
}

namespace binloc {

/// The `joints` list: [{name, axis (yaw, pitch, roll), min, max (rad), max_speed (rad/s)}, ...],
/// each key defaulting to JointSpec's. Throws std::runtime_error naming a bad key.
std::vector<JointSpec> jointsFromYaml(const YAML::Node& list);

/// Keeps `defaults` for absent keys. Throws std::runtime_error naming an unknown or malformed
/// key with its bounds and unit, or what ControllerParams::validate() rejects.
ControllerParams controllerParamsFromYaml(const YAML::Node& section, ControllerParams defaults = {});

}  // namespace binloc
