#pragma once
// ControllerParams from a YAML map (the `controller` section of a params or scenario file):
// the keys are the field names; the motion limits sit in a nested `limits` map and the head's
// joints in a `joints` list; `base` is "holonomic" or "differential". The ITD model has no keys:
// it is fitted to the HRTF file (itd_fit.h).
#include <vector>

#include "binloc/control/controller_params.h"

namespace YAML { class Node; }

namespace binloc {

/// The `joints` list: [{name, axis (yaw, pitch, roll), min, max (rad), max_speed (rad/s)}, ...],
/// each key defaulting to JointSpec's. Throws std::runtime_error naming a bad key.
std::vector<JointSpec> jointsFromYaml(const YAML::Node& list);

/// Keeps `defaults` for absent keys. Throws std::runtime_error naming an unknown or malformed
/// key, or what ControllerParams::validate() rejects.
ControllerParams controllerParamsFromYaml(const YAML::Node& section, ControllerParams defaults = {});

}  // namespace binloc
