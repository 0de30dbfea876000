// The filter on rendered scenes: the stage-1 renderer makes the ear signals of a band-noise
// source (the paper's: 1 kHz centre, 1 kHz wide) at 20 dB SNR around the moving KEMAR head, and
// the stage-1 estimator turns each 50 ms window into the likelihood the filter assimilates.
// Rendering dominates the cost, so one 5 s scene per seed serves every check, at checkpoints:
//   0 - 1 s    head still              -> both front and back hypotheses kept
//   1 - 2 s    head turns by 30 deg    -> front/back resolved
//   2 - 4.5 s  head slides 1.2 m along its interaural axis, then holds until 5 s -> range
//              within 10%, and the NEES of the last second inside its chi-square band.
// 50 seeds (source signal, sensor noise, odometry error as the filter's process model assumes),
// one HRTF load for all, default filter parameters but the likelihood width floor (see below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/render/binaural_renderer.h"
#include "scene_runner.h"

using namespace binloc;

namespace {

constexpr int kSeeds = 50;

const HrtfSet& kemar() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0);
  return set;
}

// Stage 1 on rendered audio, one window per filter step. The estimator (costly to build: it
// tabulates the HRTF on its bins) is shared by the seeds and reset for each.
class RenderedMeasure {
 public:
  RenderedMeasure(AzimuthEstimator& estimator, int seed, const LikelihoodMixtureParams& params)
      : estimator_(estimator), params_(params), buffer_(2 * estimator_.windowFrames()) {
    estimator_.reset();
    const double fs = kemar().sampleRate();
    RendererParams rp;
    rp.snr_db = 20.0;
    rp.noise_seed = 7000 + seed;
    renderer_ = std::make_unique<BinauralRenderer>(
        kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000.0, 1000.0, 9000 + seed), rp);
  }
  LikelihoodMixture operator()(const scene::Window& w) {
    renderer_->render(w.start, w.end, buffer_.data(), estimator_.windowFrames());
    const WindowResult& r = estimator_.process(buffer_.data(), estimator_.windowFrames());
    if (!r.active) return {};
    return approximateLikelihood(r.azimuth, r.log_likelihood, params_);
  }

 private:
  AzimuthEstimator& estimator_;
  LikelihoodMixtureParams params_;
  std::unique_ptr<BinauralRenderer> renderer_;
  std::vector<float> buffer_;
};

enum Checkpoint { kStill, kTurned, kSlid };

// The outcomes of every seed at the three checkpoints, computed once for all tests.
const std::vector<std::vector<scene::Outcome>>& outcomes() {
  static const std::vector<std::vector<scene::Outcome>> all = [] {
    const scene::Scene sc{Eigen::Vector2d(1.5, 1.2),  // 1.92 m at 38.7 deg
                          scene::stillTurnSlide(1.0, 2.0, deg2rad(30.0), 4.5, 1.2), 5.0, 1.0};
    // The scenes render with the estimator's own HRTF and exact timing, so the likelihood's
    // curvature is its true width: the floor drops from its default (2 deg, for real heads) to 0.1.
    FilterParams params;
    params.likelihood.min_sigma = deg2rad(0.1);
    AzimuthEstimator estimator(kemar(), kemar().sampleRate());
    std::vector<std::vector<scene::Outcome>> runs;
    for (int seed = 0; seed < kSeeds; ++seed) {
      RenderedMeasure measure(estimator, seed, params.likelihood);
      std::mt19937 odometry_rng(3000 + seed);
      runs.push_back(scene::runCheckpoints(
          sc, params, [&](const scene::Window& w) { return measure(w); }, {1.0, 2.0, 5.0}, &odometry_rng));
    }
    return runs;
  }();
  return all;
}

}  // namespace

TEST(RenderedScenes, StaticHeadKeepsBothFrontAndBack) {
  int kept = 0;
  for (const auto& run : outcomes()) {
    ASSERT_EQ(run.size(), 3u);
    ASSERT_TRUE(run[kStill].initialised);
    kept += run[kStill].wrong_side_weight > 0.1 && run[kStill].wrong_side_weight < 0.9;
  }
  EXPECT_EQ(kept, kSeeds);
}

TEST(RenderedScenes, RotationOf30DegreesResolvesFrontBack) {
  int resolved = 0;
  for (const auto& run : outcomes()) resolved += run[kTurned].wrong_side_weight < 0.01;
  EXPECT_GE(resolved, 49);
}

TEST(RenderedScenes, LateralTranslationRecoversRange) {
  int within = 0;
  double worst = 0.0;
  for (const auto& run : outcomes()) {
    const double error = std::abs(run[kSlid].best_range - run[kSlid].true_range) / run[kSlid].true_range;
    within += error < 0.1;
    worst = std::max(worst, error);
  }
  std::printf("range within 10%%: %d of %d runs, worst relative error %.3f\n", within, kSeeds, worst);
  EXPECT_GE(within, 49);
}

TEST(RenderedScenes, AverageNeesInsideTheChiSquareBand) {
  // As in the synthetic test: 50 * (average NEES) ~ chi2(100), 95% band [74.22, 129.56] / 50.
  double sum = 0.0;
  for (const auto& run : outcomes()) sum += run[kSlid].mean_nees;
  const double nees = sum / kSeeds;
  RecordProperty("average_nees", std::to_string(nees));
  std::printf("average NEES over the last second, %d runs: %.3f (95%% band %.3f .. %.3f)\n", kSeeds, nees,
              74.22 / kSeeds, 129.56 / kSeeds);
  EXPECT_GT(nees, 74.22 / kSeeds);
  EXPECT_LT(nees, 129.56 / kSeeds);
}
