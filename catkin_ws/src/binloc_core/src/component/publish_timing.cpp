#include "binloc/component/publish_timing.h"

namespace binloc {
namespace component {

// A minute of each: the posterior at 20 Hz, the command at 10 Hz.
PublishTiming::PublishTiming() : posterior_(1200), command_(600) {}

std::string PublishTiming::openLog(const std::string& path) {
  log_.open(path);
  return log_ ? "" : "cannot write the timing log " + path;
}

void PublishTiming::posteriorPublished(const PortHeader& header, std::int64_t published_ns) {
  if (header.audio_arrival_ns <= 0) return;
  posterior_.add(static_cast<double>(published_ns - header.audio_arrival_ns) * 1e-9);
  logPort("posterior", header, published_ns);
}

void PublishTiming::commandPublished(const PortHeader& header, std::int64_t published_ns) {
  if (header.audio_arrival_ns <= 0) return;
  command_.add(static_cast<double>(published_ns - header.audio_arrival_ns) * 1e-9);
  logPort("command", header, published_ns);
}

void PublishTiming::logPort(const char* kind, const PortHeader& header, std::int64_t published_ns) {
  if (!log_) return;
  log_ << kind << ',' << header.seq << ',' << header.audio_arrival_ns << ',' << published_ns << ',' << header.release_ns
       << '\n';
}

void PublishTiming::stateRead(const StatePort& state) {
  if (!log_ || state.task_count != 2) return;
  const rt::TaskStats& filter = state.tasks[0];
  const rt::TaskStats& control = state.tasks[1];
  log_ << "state," << state.header.seq << ',' << filter.jitter_last_ns << ',' << filter.compute_last_ns << ','
       << control.compute_last_ns << ',' << filter.deadline_misses << ',' << control.deadline_misses << ','
       << filter.cycles << '\n';
}

PublishTiming::Latency PublishTiming::summary(rt::RollingPercentiles& samples) {
  Latency l;
  l.count = samples.count();
  l.p50 = samples.percentile(0.5);
  l.p99 = samples.percentile(0.99);
  return l;
}

}  // namespace component
}  // namespace binloc
