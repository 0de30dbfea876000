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
#include <string>
#include <vector>

#include "binloc/io/cli.h"
#include "stdin_lines.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  namespace cli = binloc::cli;
  std::string path = "/tmp/binloc_can.sock", drop = "0", delay = "0";
  unsigned seed = 1;
  CLI::App app{"The simulated CAN bus server: CAN nodes (binloc_can_sim, the nodelets) connect to sim:PATH.",
               "binloc_can_bus"};
  cli::setUp(&app, BINLOC_VERSION);
  app.add_option("--socket", path, "the Unix socket the nodes connect to");
  app.add_option("--drop", drop, "fraction of frames dropped, 0..1");
  app.add_option("--delay-ms", delay, "ms added to every frame's delivery");
  app.add_option("--seed", seed, "seed of the drops");
  app.footer(
      "Faults at run time: one command per line on stdin (the grammar of the nodelet's ~inject):\n"
      "  drop RATE | delay MS | clear | error CLASS [TARGET] | busoff MS [TARGET] (0: until restart) |\n"
      "  restart [TARGET] | disconnect TARGET | status\n"
      "each answered on stdout by one line 'ok REPLY' or 'error REPLY'. Runs until SIGINT or SIGTERM.\n" +
      cli::exitStatuses("the socket cannot be served"));
  if (const int status = cli::parse(&app, argc, argv); status >= 0) return status;
  binloc_drivers::can::SimCanBus bus(path, seed);
  std::string reply;
  if (!bus.execute("drop " + drop, &reply) || !bus.execute("delay " + delay, &reply))
    return cli::usageError(app, reply);
  try {
    bus.start();
  } catch (const binloc_drivers::can::CanBusError& e) {
    std::fprintf(stderr, "binloc_can_bus: %s\n", e.what());
    return cli::kBadInput;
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
