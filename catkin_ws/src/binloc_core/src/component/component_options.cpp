#include <cmath>
#include <sstream>

#include "binloc/component/component.h"

namespace binloc {
namespace component {

double ComponentOptions::controlPeriod() const {
  return 1e-9 * static_cast<double>(filter_period_ns) * static_cast<double>(control_multiple);
}

std::string ComponentOptions::validate(double controller_period) const {
  std::ostringstream e;
  if (filter_period_ns <= 0 || control_multiple < 1) {
    e << "component options: filter_period_ns (" << filter_period_ns << ") must be > 0 and control_multiple ("
      << control_multiple << ") >= 1";
  } else if (audio_slots == 0 || pose_slots == 0 || pose_history == 0) {
    e << "component options: audio_slots, pose_slots and pose_history must be >= 1";
  } else if (!(std::abs(controller_period - controlPeriod()) <= 1e-9)) {
    // The controller's acceleration limits and the horizon planner's steps are per
    // controller.period: another value than the task's would break both.
    e << "parameter 'controller.period' is " << controller_period << " s; it must be the control task's period, "
      << controlPeriod() << " s: set controller.period to " << controlPeriod() << " or remove it";
  }
  return e.str();
}

}  // namespace component
}  // namespace binloc
