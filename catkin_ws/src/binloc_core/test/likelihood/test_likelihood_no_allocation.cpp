#include <random>

#include <gtest/gtest.h>

#include "../render/allocation_counter.h"
#include "binloc/likelihood/azimuth_estimator.h"

namespace binloc {
namespace {

// The real-time component calls process() at 20 Hz: no heap allocation after construction,
// for valid, silent and non-finite windows alike, with the elevated rings of -20..+40 deg
// (the marginal over elevation included).
TEST(AzimuthEstimator, ProcessDoesNotAllocate) {
  LikelihoodParams p;
  p.elevation_min_deg = -20.0;
  p.elevation_max_deg = 40.0;
  const HrtfSet hrtf = HrtfSet::load(kDefaultSofaPath, 1.0, 0.0, p.elevationsDeg());
  ASSERT_EQ(hrtf.elevated().size(), 6u);
  p.calibration_windows = 100;
  AzimuthEstimator est(hrtf, hrtf.sampleRate(), p);
  std::vector<float> noise(2 * est.windowFrames()), zeros(noise.size(), 0.0f), bad(noise.size(), 0.1f);
  std::mt19937 rng(1);
  std::normal_distribution<float> normal(0.0f, 0.01f);
  for (float& v : noise) v = normal(rng);
  bad[3] = std::numeric_limits<float>::quiet_NaN();
  {  // the counter sees allocations (else this test could not fail)
    const long start = binloc_test::g_allocations.load();
    std::vector<float> probe(16);
    EXPECT_GT(binloc_test::g_allocations.load(), start);
  }
  const long before = binloc_test::g_allocations.load();
  for (int i = 0; i < 5; ++i) {
    est.process(noise.data(), est.windowFrames());
    est.process(zeros.data(), est.windowFrames());
    est.process(bad.data(), est.windowFrames());
  }
  EXPECT_EQ(binloc_test::g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace binloc
