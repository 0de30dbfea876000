// binloc_can_bench: whole-run measurement of the CAN neck path in real time.
//   binloc_can_bench [--seconds S] [--sync-ms P] [--rt PRIORITY]
// A SimCanBus, a SimDrive thread (1 kHz, reacting to frames as they arrive) and a
// NeckDriveMaster thread on absolute SYNC deadlines (clock_nanosleep), as in CanNeckNodelet.
// A commander thread sends a new velocity command at random instants; a sniffer node on the bus
// time-stamps every frame. Reported, p50/p99/max:
//   command-to-frame latency: from commandVelocity() to the RPDO2 carrying that value on the bus;
//   SYNC period jitter: |interval between consecutive SYNC frames - period| as the sniffer sees it
//     (this includes the bus server's and the sniffer's own scheduling);
//   wake-up lateness of the master thread past its absolute deadline (the loop's own jitter).
// With --rt P every thread runs SCHED_FIFO (master P, drive P-1, bus server and sniffer P-2,
// which they inherit from the main thread).
#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/canopen_network.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <binloc_drivers/can/sim_drive.h>
#include <poll.h>
#include <pthread.h>
#include <time.h>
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

using namespace binloc_drivers;

namespace {

double now() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void sleepUntil(double t) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(t);
  ts.tv_nsec = static_cast<long>((t - static_cast<double>(ts.tv_sec)) * 1e9);
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

void realtime(int priority) {
  if (priority <= 0) return;
  sched_param sp{};
  sp.sched_priority = priority;
  if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) != 0) {
    std::fprintf(stderr, "binloc_can_bench: SCHED_FIFO refused, normal scheduling\n");
  }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1) + 0.5)))];
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0, sync_ms = 10.0;
  int rt = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seconds") seconds = std::atof(argv[i + 1]);
    else if (a == "--sync-ms") sync_ms = std::atof(argv[i + 1]);
    else if (a == "--rt") rt = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: binloc_can_bench [--seconds S] [--sync-ms P] [--rt PRIORITY]\n");
      return 2;
    }
  }
  realtime(rt > 2 ? rt - 2 : 0);  // inherited by the bus server thread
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
  std::thread drive_thread([&] {
    realtime(rt > 0 ? rt - 1 : 0);
    canopen::SimDrive drive(dc);
    while (running) {
      pollfd p{drive.fd(), POLLIN, 0};
      ::poll(&p, 1, 1);
      drive.step(now());
    }
  });
  canopen::CanopenNetwork network(nc);
  canopen::NeckDriveMaster& master = network.addDrive(mc);
  std::vector<double> late;  // written by the master thread only, read after it is joined
  late.reserve(static_cast<size_t>(seconds / nc.sync_period_s) + 1000);
  std::atomic<bool> measuring{false};
  std::thread master_thread([&] {
    realtime(rt);
    double next = now();
    while (running) {
      next += nc.sync_period_s;
      sleepUntil(next);
      const double t = now();
      if (measuring && late.size() < late.capacity()) late.push_back(t - next);
      network.step(t);
    }
  });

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
    running = false;
    master_thread.join();
    drive_thread.join();
    return 1;
  }

  std::mutex m;
  std::vector<std::pair<long, double>> sent;  // (velocity counts, time of the command)
  std::thread commander([&] {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> gap(0.003, 0.027), speed(-2.0, 2.0);
    const double cpr = mc.counts_per_revolution / 6.283185307179586;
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
    if (sniffer->read(f, 10) != can::ReadStatus::kFrame) continue;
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
  master_thread.join();
  drive_thread.join();
  bus.stop();
  std::printf("{\"seconds\": %.1f, \"sync_ms\": %.1f, \"rt_priority\": %d, \"commands\": %zu, \"matched\": %zu, "
              "\"latency_ms\": {\"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}, "
              "\"sync_jitter_ms\": {\"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}, \"syncs\": %zu, "
              "\"wakeup_late_ms\": {\"p50\": %.3f, \"p99\": %.3f, \"max\": %.3f}, "
              "\"final_drive_state\": \"%s\", \"emcy\": %llu, \"last_emcy\": \"%s\"}\n",
              seconds, sync_ms, rt, sent.size(), latencies.size(), 1e3 * percentile(latencies, 0.5),
              1e3 * percentile(latencies, 0.99), 1e3 * percentile(latencies, 1.0), 1e3 * percentile(jitter, 0.5),
              1e3 * percentile(jitter, 0.99), 1e3 * percentile(jitter, 1.0), jitter.size() + 1,
              1e3 * percentile(late, 0.5), 1e3 * percentile(late, 0.99), 1e3 * percentile(late, 1.0),
              canopen::cia402::stateName(final_status.drive_state),
              static_cast<unsigned long long>(final_status.emcy_count), final_status.last_emcy.c_str());
  return 0;
}
