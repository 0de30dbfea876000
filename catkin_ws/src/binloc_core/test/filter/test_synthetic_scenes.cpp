// The filter on scenes whose measurements are synthetic likelihoods: the exact model the filter
// assumes (a front bump at the noisy true azimuth and an equal bump at its front/back mirror).
// They isolate the filter from stage 1; the rendered scenes (test_rendered_scenes) add it.
#include <gtest/gtest.h>

#include <random>

#include "binloc/rt/angles.h"
#include "binloc/filter/likelihood_mixture.h"
#include "scene_runner.h"

using namespace binloc;

namespace {

constexpr int kSeeds = 50;

// Every seed draws its own measurement noise and odometry error.
template <class Check>
void runSeeds(const scene::Scene& sc, Check check) {
  for (int seed = 0; seed < kSeeds; ++seed) {
    std::mt19937 rng(1000 + seed), odometry_rng(5000 + seed);
    const scene::Outcome o = scene::run(sc, FilterParams{}, scene::syntheticMeasure(rng), &odometry_rng);
    ASSERT_TRUE(o.initialised);
    check(o);
  }
}

const Eigen::Vector2d kSource(1.5, 1.2);  // 1.92 m at 38.7 deg

}  // namespace

TEST(SyntheticScenes, StaticHeadKeepsBothFrontAndBack) {
  int kept = 0;
  runSeeds({kSource, scene::staticHead(), 4.0}, [&](const scene::Outcome& o) {
    kept += o.wrong_side_weight > 0.3 && o.wrong_side_weight < 0.7;
    // Without motion there is no parallax: the range stays spread over many hypotheses.
    EXPECT_GT(o.hypotheses, 4);
  });
  EXPECT_EQ(kept, kSeeds);
}

TEST(SyntheticScenes, RotationResolvesFrontBack) {
  int resolved = 0;
  runSeeds({kSource, scene::rotation(deg2rad(30.0), 0.5, 2.0), 3.0},
           [&](const scene::Outcome& o) { resolved += o.wrong_side_weight < 0.01; });
  EXPECT_GE(resolved, 49);
}

TEST(SyntheticScenes, LateralTranslationRecoversRange) {
  // A 1.2 m slide across the line of sight at 3 deg per window: the range's rms error is ~3%
  // (with 0.8 m it is ~5%, and 10% would be only a two-sigma bound).
  int within = 0;
  runSeeds({kSource, scene::lateral(1.2, 0.5, 4.0), 4.5},
           [&](const scene::Outcome& o) { within += std::abs(o.best_range - o.true_range) < 0.1 * o.true_range; });
  EXPECT_GE(within, 49);
}

TEST(SyntheticScenes, AverageNeesInsideTheChiSquareBand) {
  // Average over 50 runs of a 2-D NEES: 50 * mean ~ chi2(100) for a consistent filter; its 95%
  // band is [74.22, 129.56] / 50 (scipy.stats.chi2.ppf([0.025, 0.975], 100)). Each run's value is
  // itself the mean over its last second, so this band is the conservative one.
  double sum = 0.0;
  runSeeds({kSource, scene::stillTurnSlide(0.0, 2.0, deg2rad(45.0), 5.0, 0.8), 6.0},
           [&](const scene::Outcome& o) { sum += o.mean_nees; });
  const double nees = sum / kSeeds;
  RecordProperty("average_nees", std::to_string(nees));
  EXPECT_GT(nees, 74.22 / kSeeds);
  EXPECT_LT(nees, 129.56 / kSeeds);
}
