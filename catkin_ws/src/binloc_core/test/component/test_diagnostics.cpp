// The diagnostics policy: which level and text each state of the component gets.
#include <gtest/gtest.h>

#include <algorithm>

#include "binloc/component/diagnostics.h"

using namespace binloc::component;

namespace {
std::string value(const Status& s, const std::string& key) {
  const auto it = std::find_if(s.values.begin(), s.values.end(), [&](const auto& kv) { return kv.first == key; });
  return it == s.values.end() ? "<absent>" : it->second;
}
StatePort healthyInputs() {
  StatePort s;
  s.audio_age = 0.01;
  s.head_pose_known = true;
  return s;
}
}  // namespace

TEST(Diagnostics, ATaskIsStaleBeforeItRunsAndWarnsOnceItMissedADeadline) {
  StatePort s;
  EXPECT_EQ(taskStatus(s, 0).level, Level::kStale);
  EXPECT_EQ(taskStatus(s, 0).message, "task not running yet");
  s.task_count = 2;
  s.tasks[1].cycles = 100;
  s.tasks[1].period_ns = 100000000;
  s.fifo = true;
  const Status ok = taskStatus(s, 1);
  EXPECT_EQ(ok.level, Level::kOk);
  EXPECT_EQ(ok.message, "100 runs, no deadline miss");
  EXPECT_EQ(value(ok, "period (s)"), "0.1");
  EXPECT_EQ(value(ok, "SCHED_FIFO"), "True");
  EXPECT_EQ(value(ok, "memory locked"), "False");
  s.tasks[1].deadline_misses = 3;
  const Status late = taskStatus(s, 1);
  EXPECT_EQ(late.level, Level::kWarn);
  EXPECT_EQ(late.message, "3 deadline misses in 100 runs");
  EXPECT_EQ(value(late, "deadline misses"), "3");
  EXPECT_EQ(taskStatus(s, 2).level, Level::kStale) << "no third task";
}

TEST(Diagnostics, InputsWarnBeforeTheFirstAudioAndAreErrorsWhenAudioPoseOrNeckFail) {
  StatePort s = healthyInputs();
  EXPECT_EQ(inputStatus(s).level, Level::kOk);
  EXPECT_EQ(inputStatus(s).message, "audio, head pose and neck ok");
  s.audio_age = -1.0;
  EXPECT_EQ(inputStatus(s).level, Level::kWarn);
  EXPECT_EQ(inputStatus(s).message, "no audio yet");
  s.audio_age = 0.74;
  EXPECT_EQ(inputStatus(s).level, Level::kError);
  EXPECT_EQ(inputStatus(s).message, "no audio for 0.7 s");
  s.audio_age = 0.5;  // the limit itself is still fresh
  EXPECT_EQ(inputStatus(s).level, Level::kOk);
  s.head_pose_known = false;
  s.neck_fault = true;  // the head pose is told first
  EXPECT_EQ(inputStatus(s).message, "head pose (odom -> head) unknown");
  EXPECT_EQ(inputStatus(s).level, Level::kError);
  s.head_pose_known = true;
  EXPECT_EQ(inputStatus(s).message, "neck fault");
  EXPECT_EQ(inputStatus(s).level, Level::kError);
  s.last_exception.raise(ExceptionCode::kNoTf, "no pose at 1.5 s");
  EXPECT_EQ(value(inputStatus(s), "last exception"), "e_no_tf no pose at 1.5 s");
}

TEST(Diagnostics, BadNumbersWarnWhenSkippedSinceTheLastReportAndAreErrorsWhenAPosteriorWasThrownAway) {
  BadNumberReport report;
  StatePort s;
  EXPECT_EQ(report.report(s).level, Level::kOk);
  EXPECT_EQ(report.report(s).message, "none since the last report (0 in total)");
  s.nonfinite_chunks = 1;
  s.silent_windows = 2;
  s.filter.rejected_motions = 4;
  s.nonfinite_samples = 1000;  // samples are not numbers of their own: their chunk is counted
  const Status skipped = report.report(s);
  EXPECT_EQ(skipped.level, Level::kWarn);
  EXPECT_EQ(skipped.message, "7 bad numbers skipped since the last report (7 in total)");
  EXPECT_EQ(value(skipped, "non-finite audio samples"), "1000");
  EXPECT_EQ(report.report(s).level, Level::kOk) << "nothing new since";
  EXPECT_EQ(report.report(s).message, "none since the last report (7 in total)");
  s.posterior_rejections = 1;
  s.filter.resets = 1;
  const Status rejected = report.report(s);
  EXPECT_EQ(rejected.level, Level::kError);
  EXPECT_EQ(rejected.message, "1 non-finite posteriors not published, filter reset");
  EXPECT_EQ(report.report(s).level, Level::kOk);
  EXPECT_EQ(BadNumberReport::total(s), 9u);
}

// Clipped audio is reported like NaN/Inf: its chunks and the windows refused for it warn, the
// samples are shown but counted by their chunk.
TEST(Diagnostics, ClippedAudioWarnsWithItsCounts) {
  BadNumberReport report;
  StatePort s;
  report.report(s);
  s.clipped_chunks = 2;
  s.clipped_samples = 700;
  s.clipped_windows = 3;
  const Status clipped = report.report(s);
  EXPECT_EQ(clipped.level, Level::kWarn);
  EXPECT_EQ(clipped.message, "5 bad numbers skipped since the last report (5 in total)");
  EXPECT_EQ(value(clipped, "clipped audio chunks"), "2");
  EXPECT_EQ(value(clipped, "clipped audio samples"), "700");
  EXPECT_EQ(value(clipped, "windows refused as clipped"), "3");
}
