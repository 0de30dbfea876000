// predict() and update() must not allocate (the real-time filter task calls them at 20 Hz):
// this binary counts every call of the global operator new.
#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/filter/gm_sr_ukf.h"
#include "../common/count_operator_new.h"

using namespace binloc;

TEST(GmSrUkfRealTime, PredictAndUpdateDoNotAllocate) {
  FilterParams params;
  const long at_start = binloc_test::operator_new_calls;
  GmSrUkf filter(params);
  EXPECT_GT(binloc_test::operator_new_calls - at_start, 0) << "the counter sees the construction's reservations";
  LikelihoodMixture lik;
  lik.add({deg2rad(35.0), deg2rad(3.0), 0.6});
  lik.add({deg2rad(145.0), deg2rad(3.0), 0.4});
  const long before = binloc_test::operator_new_calls;
  // Self-initialisation, then a turning and sliding head with two-peaked likelihoods.
  for (int k = 0; k < 200; ++k) {
    filter.predict(Pose2{0.0, 0.005, deg2rad(0.5)}, 0.05);
    lik.components[0].mean = wrapAngle(lik.components[0].mean - deg2rad(0.5));
    lik.components[1].mean = wrapAngle(lik.components[1].mean + deg2rad(0.5));
    filter.update(lik);
    volatile double h = filter.entropy();  // the outputs too
    (void)h;
  }
  EXPECT_EQ(binloc_test::operator_new_calls - before, 0);
  EXPECT_TRUE(filter.initialised());
}

namespace binloc {
// GmSrUkf's fault-injection seam (as in test_bad_numbers.cpp, another binary).
struct GmSrUkfFaultInjection {
  static SqrtGaussian2& hypothesis(GmSrUkf& f, int i) { return f.tracks_[i].g; }
};
}  // namespace binloc

TEST(GmSrUkfRealTime, SkippingBadNumbersDoesNotAllocate) {
  GmSrUkf filter{FilterParams{}};
  LikelihoodMixture lik, bad;
  lik.add({deg2rad(35.0), deg2rad(3.0), 0.6});
  lik.add({deg2rad(145.0), deg2rad(3.0), 0.4});
  bad = lik;
  bad.components[1].sigma = 0.0;
  filter.update(lik);
  filter.update(lik);
  const long before = binloc_test::operator_new_calls;
  for (int k = 0; k < 50; ++k) {
    filter.predict(Pose2{0.0, 0.005, deg2rad(0.5)}, 0.05);
    filter.update(k % 3 == 0 ? bad : lik);                            // a skipped window
    filter.predict(Pose2{std::nan(""), 0.0, 0.0}, 0.05);              // a skipped motion
    GmSrUkfFaultInjection::hypothesis(filter, 0).sqrt_cov.setZero();  // a dropped hypothesis
    if (k % 10 == 0) {                                                // every one dropped: reset, self-initialisation
      for (int i = 0; i < static_cast<int>(filter.hypotheses().size()); ++i)
        GmSrUkfFaultInjection::hypothesis(filter, i).mean.x() = std::nan("");
    }
    filter.update(lik);
    volatile double h = filter.entropy();
    (void)h;
  }
  EXPECT_EQ(binloc_test::operator_new_calls - before, 0);
  EXPECT_EQ(filter.health().resets, 5u);
  EXPECT_EQ(filter.health().rejected_motions, 50u);
  EXPECT_GE(filter.health().dropped_hypotheses, 50u);
  EXPECT_TRUE(filter.initialised());
}
