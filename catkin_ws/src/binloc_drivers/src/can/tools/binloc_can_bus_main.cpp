// binloc_can_bus: the simulated CAN bus server (design.md section 6).
//   binloc_can_bus [--socket PATH] [--drop RATE] [--delay-ms MS] [--seed N]
// Faults at run time: one command per line on stdin (same grammar as the nodelet's ~inject):
//   drop RATE | delay MS | clear | error CLASS [TARGET] | busoff MS [TARGET] (0: until restart) |
//   restart [TARGET] | disconnect TARGET | status
#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "stdin_lines.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

int usage(const char* why) {
  std::fprintf(stderr,
               "binloc_can_bus: %s\nusage: binloc_can_bus [--socket PATH] [--drop RATE] "
               "[--delay-ms MS] [--seed N]\n",
               why);
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::string path = "/tmp/binloc_can.sock", drop = "0", delay = "0";
  unsigned seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(("missing value after " + a).c_str());
    const std::string v = argv[++i];
    if (a == "--socket")
      path = v;
    else if (a == "--drop")
      drop = v;
    else if (a == "--delay-ms")
      delay = v;
    else if (a == "--seed")
      seed = static_cast<unsigned>(std::strtoul(v.c_str(), nullptr, 10));
    else
      return usage(("unknown option " + a).c_str());
  }
  binloc_drivers::can::SimCanBus bus(path, seed);
  std::string reply;
  if (!bus.execute("drop " + drop, &reply) || !bus.execute("delay " + delay, &reply)) {
    return usage(reply.c_str());
  }
  try {
    bus.start();
  } catch (const binloc_drivers::can::CanBusError& e) {
    std::fprintf(stderr, "binloc_can_bus: %s\n", e.what());
    return 1;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::fprintf(stderr, "binloc_can_bus: serving %s (drop %s, delay %s ms)\n", path.c_str(), drop.c_str(),
               delay.c_str());
  binloc_drivers::tools::StdinLines input;
  std::vector<std::string> lines;
  while (!g_stop) {
    if (!input.poll(200, &lines)) ::usleep(200000);  // stdin closed: keep serving until a signal
    for (const std::string& line : lines) {
      if (line.empty()) continue;
      const bool ok = bus.execute(line, &reply);
      std::printf("%s %s\n", ok ? "ok" : "error", reply.c_str());
      std::fflush(stdout);
    }
    lines.clear();
  }
  bus.stop();
  return 0;
}
