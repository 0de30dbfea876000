// Cost of one control step per strategy (the control task runs at 10 Hz: budget 100 ms), and
// of the pieces of info_gradient.
#include <benchmark/benchmark.h>

#include "binloc/control/controller.h"
#include "binloc/control/predicted_variance.h"

using namespace binloc;

namespace {

Mixture posterior(int n) {
  Mixture m;
  for (int i = 0; i < n; ++i) {
    Hypothesis h;
    h.weight = 1.0 + i;
    h.gaussian.mean = {0.8 + 0.3 * i, (i % 2 ? 1.0 : -1.0) * 0.5};
    h.gaussian.cov << 0.1, 0.02, 0.02, 0.05;
    m.push_back(h);
  }
  return m;
}

void controlStep(benchmark::State& state, const char* strategy) {
  ControllerParams p;
  p.strategy = strategy;
  Controller c(p, ItdModel());
  const Mixture m = posterior(static_cast<int>(state.range(0)));
  JointArray neck;
  neck.add("neck_joint");
  for (auto _ : state) benchmark::DoNotOptimize(c.step(m, neck));
  state.counters["evaluations"] = c.diagnostics().horizon_evaluations;
}

void BM_ControlStep_InfoGradient(benchmark::State& s) { controlStep(s, "info_gradient"); }
void BM_ControlStep_InfoHorizon(benchmark::State& s) { controlStep(s, "info_horizon"); }
void BM_ControlStep_Circular(benchmark::State& s) { controlStep(s, "circular"); }
BENCHMARK(BM_ControlStep_InfoGradient)->Arg(2)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlStep_InfoHorizon)->Arg(2)->Arg(6)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlStep_Circular)->Arg(20)->Unit(benchmark::kMicrosecond);

void BM_PredictedVarianceGradient(benchmark::State& state) {
  const ItdModel model;
  Gaussian2 g;
  g.mean = {1.5, 0.7};
  g.cov << 0.2, 0.05, 0.05, 0.1;
  const UnscentedWeights w = UnscentedWeights::make(1, 0, 1);
  for (auto _ : state) {
    const PredictedItdVariance f(model, g, 9e-10, w);
    benchmark::DoNotOptimize(f.gradientAtZero());
  }
}
BENCHMARK(BM_PredictedVarianceGradient)->Unit(benchmark::kNanosecond);

void BM_ItdModel(benchmark::State& state) {
  const ItdModel model;
  double x = 1.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.itd(x, 0.7));
    x += 1e-9;
  }
}
BENCHMARK(BM_ItdModel)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
