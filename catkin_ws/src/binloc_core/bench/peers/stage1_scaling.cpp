// stage1_scaling: cost of one stage-1 window (AzimuthEstimator::process) as the problem grows.
//   BM_Grid/<step in 0.1 deg>:   azimuth grid 5, 1, 0.5 deg (72, 360, 720 directions), defaults else
//   BM_Band/<upper edge Hz>:     analysis band [500, upper] Hz on the 1-deg grid
//   BM_Window/<window in ms>:    analysis window length (STFT frame 1536 / hop 669 kept, so the
//                                number of frames grows with the window), 1-deg grid
// Counters: directions, bins (STFT bins in the band), frames (STFT frames per window). The input
// is the paper's band noise at 20 dB rendered by the library at 30 deg; the cost does not depend
// on the samples (no data-dependent branches besides the peak search).
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "binloc/rt/angles.h"
#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/render/binaural_renderer.h"

namespace binloc {
namespace {

const HrtfSet& kemar(double step_deg) {
  static std::map<double, HrtfSet> sets;
  auto it = sets.find(step_deg);
  if (it == sets.end()) it = sets.emplace(step_deg, HrtfSet::load(kDefaultSofaPath, step_deg)).first;
  return it->second;
}

void timeWindow(benchmark::State& state, double step_deg, LikelihoodParams p) {
  const HrtfSet& h = kemar(step_deg);
  const double fs = h.sampleRate();
  p.calibration_windows = 200;  // the detector's calibration does not change the cost of process()
  AzimuthEstimator est(h, fs, p);
  BinauralRenderer ren(h, fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 3));
  std::vector<float> x(2 * est.windowFrames());
  const Eigen::Vector2d src(std::cos(deg2rad(30.0)), std::sin(deg2rad(30.0)));
  ren.render(src, src, x.data(), est.windowFrames());
  for (auto _ : state) benchmark::DoNotOptimize(est.process(x.data(), est.windowFrames()).best_azimuth);
  state.counters["directions"] = static_cast<double>(h.size());
  state.counters["bins"] = static_cast<double>(est.bins());
  state.counters["frames"] = static_cast<double>(est.framesPerWindow());
}

void BM_Grid(benchmark::State& s) { timeWindow(s, s.range(0) / 10.0, LikelihoodParams{}); }
BENCHMARK(BM_Grid)->Arg(50)->Arg(10)->Arg(5)->ArgName("step_0.1deg")->Unit(benchmark::kMicrosecond);

void BM_Band(benchmark::State& s) {
  LikelihoodParams p;
  p.band_high_hz = static_cast<double>(s.range(0));
  timeWindow(s, 1.0, p);
}
BENCHMARK(BM_Band)->Arg(1000)->Arg(1500)->Arg(3000)->Arg(6000)->ArgName("upper_hz")->Unit(benchmark::kMicrosecond);

void BM_Window(benchmark::State& s) {
  LikelihoodParams p;
  p.window_s = s.range(0) / 1000.0;
  timeWindow(s, 1.0, p);
}
BENCHMARK(BM_Window)->Arg(35)->Arg(50)->Arg(100)->Arg(200)->ArgName("window_ms")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace binloc

BENCHMARK_MAIN();
