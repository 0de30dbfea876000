#pragma once
// The end-to-end timing of the published ports, kept by the publishing side (the ROS shell's
// publisher thread, never the tasks): the audio-to-posterior and audio-to-command latencies
// (from the arrival of the newest audio chunk a port depends on to its publication) over the
// last minute, and the optional timing log, a CSV read by bench/component_stats.py:
//   posterior,seq,audio_arrival_ns,published_ns,release_ns
//   command,seq,audio_arrival_ns,published_ns,release_ns
//   state,seq,filter jitter ns,filter compute ns,control compute ns,filter misses,control misses,filter runs
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "binloc/component/ports.h"
#include "binloc/rt/percentiles.h"

namespace binloc {
namespace component {

class PublishTiming {
 public:
  PublishTiming();

  /// Starts the timing log at `path`; "" when it is open, else why not.
  std::string openLog(const std::string& path);

  /// A port published at `published_ns` (CLOCK_MONOTONIC). Ports computed from no audio
  /// (audio_arrival_ns 0, e.g. the stop codel's zero command) are not latencies.
  void posteriorPublished(const PortHeader& header, std::int64_t published_ns);
  void commandPublished(const PortHeader& header, std::int64_t published_ns);
  /// A state port read (logged when it carries both tasks' accounts).
  void stateRead(const StatePort& state);

  struct Latency {
    std::size_t count = 0;        // samples kept
    double p50 = 0.0, p99 = 0.0;  // s (NaN without samples)
  };
  Latency posteriorLatency() { return summary(posterior_); }
  Latency commandLatency() { return summary(command_); }

 private:
  void logPort(const char* kind, const PortHeader& header, std::int64_t published_ns);
  static Latency summary(rt::RollingPercentiles& samples);

  rt::RollingPercentiles posterior_, command_;
  std::ofstream log_;
};

}  // namespace component
}  // namespace binloc
