#include "binloc/component/diagnostics.h"

#include <cstdio>
#include <sstream>

namespace binloc {
namespace component {

namespace {
template <class T>
std::string printed(const T& value) {  // as diagnostic_updater's add() prints it
  std::stringstream s;
  s << value;
  return s.str();
}
}  // namespace

void Status::add(const std::string& key, double value) { add(key, printed(value)); }
void Status::add(const std::string& key, std::uint64_t value) { add(key, printed(value)); }

Status taskStatus(const StatePort& state, std::size_t task) {
  Status status;
  if (task >= state.task_count) {
    status.level = Level::kStale;
    status.message = "task not running yet";
    return status;
  }
  const rt::TaskStats& t = state.tasks[task];
  if (t.deadline_misses > 0) {
    status.level = Level::kWarn;
    status.message = printed(t.deadline_misses) + " deadline misses in " + printed(t.cycles) + " runs";
  } else {
    status.message = printed(t.cycles) + " runs, no deadline miss";
  }
  status.add("period (s)", t.period_ns * 1e-9);
  status.add("runs", static_cast<std::uint64_t>(t.cycles));
  status.add("deadline misses", static_cast<std::uint64_t>(t.deadline_misses));
  status.add("compute last (ms)", t.compute_last_ns * 1e-6);
  status.add("compute max (ms)", t.compute_max_ns * 1e-6);
  status.add("compute mean (ms)", t.compute_mean_ns * 1e-6);
  status.add("jitter last (ms)", t.jitter_last_ns * 1e-6);
  status.add("jitter max (ms)", t.jitter_max_ns * 1e-6);
  status.add("SCHED_FIFO", state.fifo);
  status.add("memory locked", state.memory_locked);
  return status;
}

Status inputStatus(const StatePort& s) {
  Status status;
  if (s.audio_age < 0.0) {
    status.level = Level::kWarn;
    status.message = "no audio yet";
  } else if (s.audio_age > 0.5) {
    char text[64];
    std::snprintf(text, sizeof text, "no audio for %.1f s", s.audio_age);
    status.level = Level::kError;
    status.message = text;
  } else if (!s.head_pose_known) {
    status.level = Level::kError;
    status.message = "head pose (odom -> head) unknown";
  } else if (s.neck_fault) {
    status.level = Level::kError;
    status.message = "neck fault";
  } else {
    status.message = "audio, head pose and neck ok";
  }
  status.add("audio age (s)", s.audio_age);
  status.add("audio gaps", s.audio_gaps);
  status.add("audio chunks dropped", s.audio_dropped_chunks);
  status.add("filter waits for a late chunk", s.late_chunk_waits);
  status.add("windows", s.windows);
  status.add("filter steps", s.filter_steps);
  status.add("last exception", std::string(s.last_exception.name()) + " " + s.last_exception.detail);
  return status;
}

std::uint64_t BadNumberReport::total(const StatePort& s) {
  return s.nonfinite_chunks + s.nonfinite_windows + s.silent_windows + s.clipped_chunks + s.clipped_windows +
         s.nonfinite_inputs + s.filter.total() + s.posterior_rejections;
}

Status BadNumberReport::report(const StatePort& s) {
  Status status;
  const std::uint64_t all = total(s);
  const std::uint64_t rejected = s.posterior_rejections - rejections_reported_;
  const std::uint64_t fresh = all - reported_;
  if (rejected > 0) {
    status.level = Level::kError;
    status.message = printed(rejected) + " non-finite posteriors not published, filter reset";
  } else if (fresh > 0) {
    status.level = Level::kWarn;
    status.message = printed(fresh) + " bad numbers skipped since the last report (" + printed(all) + " in total)";
  } else {
    status.message = "none since the last report (" + printed(all) + " in total)";
  }
  reported_ = all;
  rejections_reported_ = s.posterior_rejections;
  status.add("non-finite audio chunks", s.nonfinite_chunks);
  status.add("non-finite audio samples", s.nonfinite_samples);
  status.add("windows with non-finite samples", s.nonfinite_windows);
  status.add("silent windows", s.silent_windows);
  status.add("clipped audio chunks", s.clipped_chunks);
  status.add("clipped audio samples", s.clipped_samples);
  status.add("windows refused as clipped", s.clipped_windows);
  status.add("non-finite poses or neck positions", s.nonfinite_inputs);
  status.add("posteriors rejected", s.posterior_rejections);
  status.add("filter: invalid likelihood points", s.filter.invalid_likelihood_points);
  status.add("filter: rejected components", s.filter.rejected_components);
  status.add("filter: rejected motions", s.filter.rejected_motions);
  status.add("filter: failed innovations", s.filter.failed_innovations);
  status.add("filter: failed downdates", s.filter.failed_downdates);
  status.add("filter: dropped hypotheses", s.filter.dropped_hypotheses);
  status.add("filter: skipped updates", s.filter.skipped_updates);
  status.add("filter: resets", s.filter.resets);
  status.add("filter: outlier windows", s.filter.outlier_windows);
  status.add("filter: re-initialisations", s.filter.reinitialisations);
  return status;
}

}  // namespace component
}  // namespace binloc
