// NeckDriveConfig::validate(): the checks of one drive's settings, shared by every front end
// (CanNeckNodelet, the benchmark, tests) so that a bad value is refused before the bring-up
// with the name of its parameter and what to give instead.
#include <binloc_drivers/can/neck_drive_master.h>

#include <cmath>
#include <string>

namespace binloc_drivers {
namespace canopen {

namespace {
bool positive(double x) { return x > 0.0 && std::isfinite(x); }
std::string got(double x) { return ", got " + std::to_string(x); }
}  // namespace

std::string NeckDriveConfig::validate() const {
  if (node_id < 1 || node_id > 127) {
    return "node_id must be 1..127 (the drive's CANopen node id), got " + std::to_string(node_id);
  }
  if (heartbeat_period_ms < 0 || heartbeat_period_ms > 65535) {
    return "heartbeat_period_ms must be 0..65535 (0x1017; 0 turns heartbeat supervision off), got " +
           std::to_string(heartbeat_period_ms);
  }
  if (!(heartbeat_timeout_factor > 1.0 && heartbeat_timeout_factor <= 16.0)) {
    return "heartbeat_timeout_factor must be in (1, 16] producer periods (6.5 rides out 6 lost heartbeats)" +
           got(heartbeat_timeout_factor);
  }
  if (!positive(sdo.timeout_s)) return "sdo_timeout must be a time > 0 s (50 ms suits 1 Mbit/s)" + got(sdo.timeout_s);
  if (sdo.max_retries < 0) return "sdo_retries must be >= 0, got " + std::to_string(sdo.max_retries);
  if (!positive(boot_timeout_s))
    return "boot_timeout must be a time > 0 s (how long a drive takes to boot)" + got(boot_timeout_s);
  if (!positive(retry_period_s)) return "retry_period must be a time > 0 s" + got(retry_period_s);
  if (!positive(counts_per_revolution)) {
    return "counts_per_revolution must be > 0 (encoder increments per joint revolution)" + got(counts_per_revolution);
  }
  if (!std::isfinite(position_offset) || !std::isfinite(home_position)) {
    return "position_offset and home_position must be finite angles in rad";
  }
  if (!(limits.position_min < limits.position_max) || !std::isfinite(limits.position_min) ||
      !std::isfinite(limits.position_max)) {
    return "position_min must be below position_max (finite, rad), got " + std::to_string(limits.position_min) +
           " and " + std::to_string(limits.position_max);
  }
  if (!positive(limits.velocity_max)) return "velocity_max must be > 0 rad/s" + got(limits.velocity_max);
  if (!positive(limits.acceleration_max)) return "acceleration_max must be > 0 rad/s^2" + got(limits.acceleration_max);
  if (!(drive_limit_margin >= 0.0 && std::isfinite(drive_limit_margin))) {
    return "drive_limit_margin must be >= 0 rad" + got(drive_limit_margin);
  }
  if (!positive(following_error_window)) {
    return "following_error_window must be > 0 rad (0x6065)" + got(following_error_window);
  }
  if (!positive(command_timeout_s)) {
    return "command_timeout must be a time > 0 s (the command watchdog; 0.3 s by default)" + got(command_timeout_s);
  }
  if (master_heartbeat_timeout_ms < 1 || master_heartbeat_timeout_ms > 65535) {
    return "master_heartbeat_timeout_ms must be 1..65535 (0x1016: how long the drive waits for the master's "
           "heartbeat before connection_loss_reaction), got " +
           std::to_string(master_heartbeat_timeout_ms);
  }
  if (connection_loss_reaction < 1 || connection_loss_reaction > 3) {
    return "connection_loss_reaction must be 1 (fault), 2 (disable voltage) or 3 (quick stop) (0x6007: what the drive "
           "does when the master is gone), got " +
           std::to_string(connection_loss_reaction);
  }
  if (max_fault_reset_pulses < 1) {
    return "max_fault_reset_pulses must be >= 1, got " + std::to_string(max_fault_reset_pulses);
  }
  return "";
}

}  // namespace canopen
}  // namespace binloc_drivers
