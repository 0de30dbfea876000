// binloc_can_bench: whole-run measurement of the CAN neck path in real time.
//   binloc_can_bench [--seconds S] [--sync-ms P] [--rt PRIORITY]
// A SimCanBus, a SimDrive stepped every millisecond and a NeckDriveMaster stepped at absolute
// SYNC deadlines, each on its own periodic executive (binloc/rt), as in SimCanDriveNodelet and
// CanNeckNodelet.
// A commander thread sends a new velocity command at random instants; a sniffer node on the bus
// time-stamps every frame. Reported, p50/p99/max:
//   command-to-frame latency: from commandVelocity() to the RPDO2 carrying that value on the bus;
//   SYNC period jitter: |interval between consecutive SYNC frames - period| as the sniffer sees it
//     (this includes the bus server's and the sniffer's own scheduling);
//   wake-up lateness of the master thread past its absolute deadline (the executive's jitter).
// With --rt P every thread runs SCHED_FIFO (master P, drive P-1, bus server and sniffer P-2,
// which they inherit from the main thread).
#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/canopen_network.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <binloc_drivers/can/sim_drive.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "binloc/io/cli.h"
#include "binloc/rt/angles.h"
#include "binloc/rt/clock.h"
#include "binloc/rt/percentiles.h"
#include "binloc/rt/periodic_executive.h"

using namespace binloc_drivers;
using binloc::rt::percentile;

namespace {

double now() { return binloc::rt::monotonicNowS(); }

binloc::rt::RealtimeOptions fifo(int priority) {
  binloc::rt::RealtimeOptions options;
  options.fifo_priority = priority;
  options.lock_memory = false;
  return options;
}

void warnIfRefused(const binloc::rt::RealtimeStatus& status) {
  if (!status.warnings.empty()) std::fprintf(stderr, "binloc_can_bench: %s\n", status.warnings.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = binloc::cli;
  double seconds = 10.0, sync_ms = 10.0;
  int rt = 0;
  CLI::App app{"Whole-run measurement of the CAN neck path in real time on the simulated bus.", "binloc_can_bench"};
  cli::setUp(&app, BINLOC_VERSION);
  app.add_option("--seconds", seconds, "s measured")->check(CLI::PositiveNumber);
  app.add_option("--sync-ms", sync_ms, "ms between SYNC frames")->check(CLI::PositiveNumber);
  app.add_option("--rt", rt, "SCHED_FIFO priority of the master (drive P-1, bus and sniffer P-2); 0: none")
      ->check(CLI::Range(0, 99));
  app.footer(
      "Prints p50/p99/max of the command-to-frame latency, the SYNC period jitter and the master's wake-up "
      "lateness.\nExit status: 0 after the run; 2 on bad usage (the option is named on stderr).");
  if (const int status = cli::parse(&app, argc, argv); status >= 0) return status;
  warnIfRefused(binloc::rt::applyRealtime(fifo(rt > 2 ? rt - 2 : 0)));  // inherited by the bus server thread
  const std::string path = "/tmp/binloc_can_bench_" + std::to_string(::getpid()) + ".sock";
  can::SimCanBus bus(path);
  bus.start();
  canopen::SimDriveConfig dc;
  dc.bus_url = "sim:" + path;
  canopen::CanopenNetworkConfig nc;
  nc.bus_url = dc.bus_url;
  nc.sync_period_s = sync_ms * 1e-3;
  canopen::NeckDriveConfig mc;
  mc.limits.velocity_max = 100.0;  // let every command through unclamped (the value identifies it)
  mc.limits.acceleration_max = 1e9;
  mc.limits.position_min = -1e6;
  mc.limits.position_max = 1e6;
  dc.motor.stop_min = -1e6;
  dc.motor.stop_max = 1e6;

  std::atomic<bool> running{true};
  std::unique_ptr<can::CanBus> sniffer = can::CanBus::open(dc.bus_url);
  canopen::SimDrive drive(dc);
  binloc::rt::PeriodicExecutive drive_loop(1000000);
  drive_loop.addTask("drive", 1, [&drive](std::int64_t) { drive.step(now()); });
  drive_loop.start(fifo(rt > 0 ? rt - 1 : 0), warnIfRefused);
  canopen::CanopenNetwork network(nc);
  canopen::NeckDriveMaster& master = network.addDrive(mc);
  std::vector<double> late;  // written by the SYNC thread only, read after it is stopped
  late.reserve(static_cast<size_t>(seconds / nc.sync_period_s) + 1000);
  std::atomic<bool> measuring{false};
  binloc::rt::PeriodicExecutive sync_loop(std::llround(nc.sync_period_s * 1e9));
  sync_loop.addTask("SYNC", 1, [&network](std::int64_t) { network.step(now()); });
  sync_loop.setCycleHook([&](std::int64_t) {
    if (measuring && late.size() < late.capacity()) late.push_back(sync_loop.stats()[0].jitter_last_ns * 1e-9);
  });
  sync_loop.start(fifo(rt), warnIfRefused);

  // Wait for operation enabled.
  master.enable();
  const double t_up = now();
  while (now() - t_up < 5.0) {
    const canopen::NeckDriveStatus s = master.status();
    if (s.phase == canopen::MasterPhase::kRunning && s.drive_state == canopen::cia402::State::kOperationEnabled) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (master.status().drive_state != canopen::cia402::State::kOperationEnabled) {
    std::fprintf(stderr, "binloc_can_bench: drive not enabled: %s\n", master.status().fault_text.c_str());
    sync_loop.stop();
    drive_loop.stop();
    return 1;
  }

  std::mutex m;
  std::vector<std::pair<long, double>> sent;  // (velocity counts, time of the command)
  std::thread commander([&] {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> gap(0.003, 0.027), speed(-2.0, 2.0);
    const double cpr = mc.counts_per_revolution / binloc::kTwoPi;
    while (running) {
      std::this_thread::sleep_for(std::chrono::duration<double>(gap(rng)));
      const double v = std::round(speed(rng) * 1000.0) / 1000.0;
      {
        std::lock_guard<std::mutex> lock(m);
        sent.emplace_back(std::lround(v * cpr), now());
      }
      master.commandVelocity(v, now());
    }
  });

  measuring = true;
  std::vector<double> latencies, jitter;
  double last_sync = -1.0;
  size_t matched = 0;
  const double end = now() + seconds;
  can_frame f;
  while (now() < end) {
    if (sniffer->read(&f, 10) != can::ReadStatus::kFrame) continue;
    const double t = now();
    if (f.can_id == canopen::kCobSync) {
      if (last_sync >= 0.0) jitter.push_back(std::fabs(t - last_sync - nc.sync_period_s));
      last_sync = t;
    } else if (f.can_id == canopen::kCobRpdo2 + mc.node_id) {
      const long v = static_cast<long>(canopen::getLeSigned(f.data + 4, 4));
      std::lock_guard<std::mutex> lock(m);
      for (size_t i = matched; i < sent.size(); ++i) {
        if (sent[i].first == v) {
          latencies.push_back(t - sent[i].second);
          matched = i + 1;
          break;
        }
      }
    }
  }
  const canopen::NeckDriveStatus final_status = master.status();  // a fault would void the figures
  running = false;
  commander.join();
  sync_loop.stop();
  drive_loop.stop();
  bus.stop();
  std::printf(
      "{\"seconds\": %.1f, \"sync_ms\": %.1f, \"rt_priority\": %d, \"commands\": %zu, \"matched\": %zu, "
      "\"latency_ms\": {\"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}, "
      "\"sync_jitter_ms\": {\"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}, \"syncs\": %zu, "
      "\"wakeup_late_ms\": {\"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}, "
      "\"final_drive_state\": \"%s\", \"emcy\": %llu, \"last_emcy\": \"%s\"}\n",
      seconds, sync_ms, rt, sent.size(), latencies.size(), 1e3 * percentile(latencies, 0.5),
      1e3 * percentile(latencies, 0.99), 1e3 * percentile(latencies, 1.0), 1e3 * percentile(jitter, 0.5),
      1e3 * percentile(jitter, 0.99), 1e3 * percentile(jitter, 1.0), jitter.size() + 1, 1e3 * percentile(late, 0.5),
      1e3 * percentile(late, 0.99), 1e3 * percentile(late, 1.0), canopen::cia402::stateName(final_status.drive_state),
      static_cast<unsigned long long>(final_status.emcy_count), final_status.last_emcy.c_str());
  return 0;
}
