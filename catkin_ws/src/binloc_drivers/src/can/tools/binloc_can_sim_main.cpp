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
#include <string>
#include <vector>

#include "binloc/io/cli.h"
#include "binloc/rt/clock.h"
#include "stdin_lines.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

using binloc::rt::monotonicNowS;
}  // namespace

int main(int argc, char** argv) {
  namespace cli = binloc::cli;
  using binloc_drivers::canopen::SimDrive;
  binloc_drivers::canopen::SimDriveConfig c;
  std::string socket = "/tmp/binloc_can.sock";
  int node_id = c.node_id;
  CLI::App app{"A simulated CiA 402 neck drive on the simulated CAN bus (binloc_can_bus).", "binloc_can_sim"};
  cli::setUp(&app, BINLOC_VERSION);
  app.add_option("--socket", socket, "the bus server's Unix socket (the drive reconnects when it goes away)");
  app.add_option("--node-id", node_id, "CANopen node id")->check(CLI::Range(1, 127));
  app.add_option("--initial-position", c.initial_position, "rad: the joint's true angle at power-on");
  app.add_option("--counts-per-rev", c.counts_per_revolution, "encoder increments per joint revolution");
  app.add_option("--stop-min", c.motor.stop_min, "rad: the lower mechanical end stop");
  app.add_option("--stop-max", c.motor.stop_max, "rad: the upper mechanical end stop");
  app.footer(
      "Faults at run time, one per line on stdin: following-error | over-current | heartbeat-stop.\n"
      "Runs until SIGINT or SIGTERM.\n"
      "Exit status: 0 after SIGINT or SIGTERM (a missing bus is waited for, not an error); 2 on bad usage "
      "(the option is named on stderr).");
  if (const int status = cli::parse(&app, argc, argv); status >= 0) return status;
  c.node_id = static_cast<uint8_t>(node_id);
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
