// Time per GmSrUkf step (predict + update with a two-component front/back likelihood) against
// the number of hypotheses, and of the likelihood-mixture approximation on a 1-degree grid.
// Goal (issue 4): at most 0.3 ms per step at 64 hypotheses on one core.
#include <benchmark/benchmark.h>

#include <cmath>

#include "binloc/rt/angles.h"
#include "binloc/filter/gm_sr_ukf.h"

using namespace binloc;

namespace {

// N hypotheses, half along the front bearing and half along its mirror, ranges 0.5 .. 5 m;
// merging and pruning off so that the count stays N: every step pairs N hypotheses with both
// components (2N square-root UKF updates), sorts the 2N, and keeps N.
GmSrUkf makeFilter(int n) {
  FilterParams p;
  p.max_hypotheses = n;
  p.merge_distance = 0.0;
  p.prune_weight = 0.0;
  GmSrUkf filter(p);
  Mixture prior;
  for (int i = 0; i < n; ++i) {
    const double theta = (i % 2 == 0) ? deg2rad(40.0) : deg2rad(140.0);
    const double r = 0.5 * std::pow(10.0, (i / 2) / std::max(1.0, n / 2.0 - 1.0));
    Hypothesis h;
    h.weight = 1.0;
    h.gaussian.mean = r * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    h.gaussian.cov = Eigen::Vector2d(0.05 * r * r, 0.001 * r * r).asDiagonal();
    prior.push_back(h);
  }
  filter.initialise(prior);
  return filter;
}

void BM_FilterStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  GmSrUkf filter = makeFilter(n);
  LikelihoodMixture lik;
  lik.add({deg2rad(40.0), deg2rad(0.5), 0.5});
  lik.add({deg2rad(140.0), deg2rad(0.5), 0.5});
  const Pose2 still{0.0, 0.0, 0.0};
  for (auto _ : state) {
    filter.predict(still, 0.05);
    filter.update(lik);
    benchmark::DoNotOptimize(filter.hypotheses().data());
  }
  state.counters["hypotheses"] = static_cast<double>(filter.hypotheses().size());
  state.counters["pair_updates"] = 2.0 * n;
}
BENCHMARK(BM_FilterStep)->Arg(1)->Arg(8)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMicrosecond);

void BM_FilterOutputs(benchmark::State& state) {
  // What a caller reads after each step: the moment-matched Gaussian and its entropy.
  GmSrUkf filter = makeFilter(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(filter.momentMatched());
    benchmark::DoNotOptimize(filter.entropy());
  }
}
BENCHMARK(BM_FilterOutputs)->Arg(64)->Unit(benchmark::kMicrosecond);

void BM_ApproximateLikelihood(benchmark::State& state) {
  // A two-peaked log-likelihood on the 360-point grid (front/back, as stage 1 gives).
  std::vector<double> grid, ll;
  for (int d = -180; d < 180; ++d) {
    const double t = deg2rad(d), a = angleDiff(t, deg2rad(40.3)), b = angleDiff(t, deg2rad(139.2));
    grid.push_back(t);
    ll.push_back(std::max(-2000.0 * a * a, -2000.0 * b * b - 80.0));
  }
  LikelihoodMixture out;
  const LikelihoodMixtureParams params;
  for (auto _ : state) {
    approximateLikelihood(grid, ll, params, &out);
    benchmark::DoNotOptimize(out.count);
  }
}
BENCHMARK(BM_ApproximateLikelihood)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
