// binloc_can_sim: a simulated CiA 402 neck drive on a CAN bus.
//   binloc_can_sim --socket PATH --node-id N [--initial-position RAD] [--counts-per-rev N]
//                  [--stop-min RAD] [--stop-max RAD]
// Faults at run time, one per line on stdin: following-error | over-current | heartbeat-stop.
// The drive connects to sim:PATH (reconnecting if the bus goes away) and reacts to each frame
// as it arrives; its motor is integrated in real time.
#include <binloc_drivers/can/sim_drive.h>
#include <poll.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "binloc/rt/clock.h"
#include "stdin_lines.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

int usage(const std::string& why) {
  std::fprintf(stderr,
               "binloc_can_sim: %s\nusage: binloc_can_sim --socket PATH --node-id N "
               "[--initial-position RAD] [--counts-per-rev N] [--stop-min RAD] [--stop-max RAD]\n",
               why.c_str());
  return 2;
}

using binloc::rt::monotonicNowS;
}  // namespace

int main(int argc, char** argv) {
  using binloc_drivers::canopen::SimDrive;
  binloc_drivers::canopen::SimDriveConfig c;
  std::string socket = "/tmp/binloc_can.sock";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage("missing value after " + a);
    const std::string v = argv[++i];
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const bool numeric = *end == '\0';
    if (a == "--socket")
      socket = v;
    else if (!numeric)
      return usage("not a number for " + a + ": " + v);
    else if (a == "--node-id") {
      if (x < 1 || x > 127) return usage("--node-id must be 1..127");
      c.node_id = static_cast<uint8_t>(x);
    } else if (a == "--initial-position")
      c.initial_position = x;
    else if (a == "--counts-per-rev")
      c.counts_per_revolution = x;
    else if (a == "--stop-min")
      c.motor.stop_min = x;
    else if (a == "--stop-max")
      c.motor.stop_max = x;
    else
      return usage("unknown option " + a);
  }
  c.bus_url = "sim:" + socket;
  SimDrive drive(c);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::fprintf(stderr, "binloc_can_sim: node %u on %s\n", c.node_id, c.bus_url.c_str());
  binloc_drivers::tools::StdinLines input;
  std::vector<std::string> lines;
  while (!g_stop) {
    pollfd p{drive.fd(), POLLIN, 0};
    ::poll(&p, 1, 1);  // react to SYNC at once, integrate the motor at least every millisecond
    input.poll(0, &lines);
    for (const std::string& line : lines) {
      if (line == "following-error") {
        drive.inject(SimDrive::Fault::kFollowingError, monotonicNowS());
      } else if (line == "over-current") {
        drive.inject(SimDrive::Fault::kOverCurrent, monotonicNowS());
      } else if (line == "heartbeat-stop") {
        drive.inject(SimDrive::Fault::kHeartbeatStop, monotonicNowS());
      } else if (!line.empty()) {
        std::fprintf(stderr, "binloc_can_sim: unknown fault '%s' (following-error, over-current, heartbeat-stop)\n",
                     line.c_str());
      }
    }
    lines.clear();
    drive.step(monotonicNowS());
  }
  return 0;
}
