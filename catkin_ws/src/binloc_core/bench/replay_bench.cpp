// Real-time factor of the offline replay on a 60 s recording (the KEMAR head turning back and
// forth and sliding, a band-noise source at 20 dB SNR): the OfflinePipeline alone (stage 1 and
// stage 2 over the audio already in memory; its real_time_factor is on CPU time), and
// binloc_replay end to end (WAV and CSV reading, HRTF load, resampling when the WAV is not at
// 44.1 kHz, pipeline, EST.csv), on wall and on its own CPU time. Goal (issue 4): >= 100x.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "binloc/io/resample.h"
#include "binloc/io/wav.h"
#include "binloc/replay/offline_pipeline.h"
#include "../test/replay/recording.h"

using namespace binloc;

namespace {

constexpr double kDuration = 60.0;

Pose2 head(double t) { return {0.3 * std::sin(0.2 * t), 0.5 * std::sin(0.1 * t), 0.8 * std::sin(0.5 * t)}; }

const binloc::testing::Recording& recording() {
  static const auto rec = binloc::testing::renderRecording(Eigen::Vector2d(1.5, 2.0), head, kDuration, 77);
  return rec;
}

void BM_PipelineRealTimeFactor(benchmark::State& state) {
  const auto& rec = recording();
  size_t rows_per_run = 0;
  for (auto _ : state) {
    state.PauseTiming();  // stage 1's set-up (HRTF tables on its bins) is not per-audio-second work
    OfflinePipeline pipeline(binloc::testing::kemar(), PipelineParams{});
    state.ResumeTiming();
    for (size_t i = 0; i < rec.trajectory.size(); ++i) pipeline.addPose(rec.trajectory.time(i), rec.trajectory.pose(i));
    pipeline.addAudio(rec.audio.samples.data(), rec.audio.frames());
    std::vector<EstimateRow> rows;
    pipeline.process(&rows);
    rows_per_run = rows.size();
    benchmark::DoNotOptimize(rows.data());
  }
  state.counters["audio_s"] = kDuration;
  state.counters["rows"] = static_cast<double>(rows_per_run);
  state.counters["real_time_factor"] =
      benchmark::Counter(kDuration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PipelineRealTimeFactor)->Unit(benchmark::kMillisecond)->Iterations(3);

double childCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Argument: the WAV's sample rate (44100 = the HRTF's, 48000 = resampled by the tool).
void BM_ReplayCliRealTimeFactor(benchmark::State& state) {
  const auto& rec = recording();
  const std::string dir = "/tmp/binloc_replay_bench_" + std::to_string(::getpid());
  const std::string wav = dir + "_in.wav", traj = dir + "_traj.csv", out = dir + "_est.csv";
  const double rate = static_cast<double>(state.range(0));
  writeWav(wav, rate == rec.audio.sample_rate ? rec.audio : resample(rec.audio, rate), WavFormat::kInt16);
  {
    std::ofstream csv(traj);
    csv.precision(10);
    csv << "t,x,y,yaw\n";
    for (size_t i = 0; i < rec.trajectory.size(); ++i)
      csv << rec.trajectory.time(i) << ',' << rec.trajectory.pose(i).x << ',' << rec.trajectory.pose(i).y << ','
          << rec.trajectory.pose(i).yaw << '\n';
  }
  const std::string command =
      std::string(BINLOC_REPLAY_EXE) + " --wav " + wav + " --trajectory " + traj + " --out " + out;
  const double cpu_before = childCpuSeconds();
  for (auto _ : state)
    if (std::system(command.c_str()) != 0) state.SkipWithError("binloc_replay failed");
  const double runs = static_cast<double>(state.iterations());
  // Wall-clock rate, and the rate on the tool's own CPU time (what a loaded machine cannot spoil).
  state.counters["real_time_factor"] = benchmark::Counter(kDuration * runs, benchmark::Counter::kIsRate);
  state.counters["cpu_real_time_factor"] = kDuration * runs / (childCpuSeconds() - cpu_before);
  std::remove(wav.c_str());
  std::remove(traj.c_str());
  std::remove(out.c_str());
}
BENCHMARK(BM_ReplayCliRealTimeFactor)
    ->Arg(44100)
    ->Arg(48000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
