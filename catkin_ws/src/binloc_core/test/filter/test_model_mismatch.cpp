// The filter under model mismatch (issue 18): measurements that no static source explains must
// not make it confidently wrong. The range floor against the collapse onto the head centre, and
// the innovation statistics that inflate the covariance, against independent computations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/filter/innovation_consistency.h"
#include "binloc/rt/angles.h"

using namespace binloc;

namespace {

LikelihoodMixture frontBackPair(double rad, double sigma_deg = 3.0) {
  LikelihoodMixture lik;
  lik.add({rad, deg2rad(sigma_deg), 0.5});
  lik.add({frontBackMirror(rad), deg2rad(sigma_deg), 0.5});
  return lik;
}

struct Collapse {
  double min_range = 1e9;    // nearest hypothesis mean over the run
  double min_entropy = 1e9;  // of the moment-matched posterior
};

// The head turns at 15 deg/s while the measured azimuth stays where it was: what a talker above
// the ears does near the interaural axis, where its lateral angle stalls below 90 deg. No static
// source explains it; bearing-only updates explain it by pulling every hypothesis towards the
// head centre, where a bearing changes fast (the range halves every 0.6 s).
Collapse stalledAzimuthUnderRotation(const FilterParams& fp) {
  GmSrUkf filter(fp);
  const double stalled = deg2rad(100.0);
  filter.update(frontBackPair(stalled));
  Collapse c;
  for (int k = 0; k < 80; ++k) {
    filter.predict(Pose2{0.0, 0.0, deg2rad(0.75)}, 0.05);
    filter.update(frontBackPair(stalled));
    for (const Hypothesis& h : filter.hypotheses()) c.min_range = std::min(c.min_range, h.gaussian.mean.norm());
    c.min_entropy = std::min(c.min_entropy, filter.entropy());
  }
  return c;
}

}  // namespace

TEST(ModelMismatch, NoHypothesisCollapsesOntoTheHeadCentre) {
  FilterParams fp;
  const Collapse kept = stalledAzimuthUnderRotation(fp);
  EXPECT_GE(kept.min_range, fp.range_floor - 1e-12);
  fp.range_floor = 0.0;  // without the floor: the collapse the issue saw (0 m, -25 nats)
  const Collapse collapsed = stalledAzimuthUnderRotation(fp);
  EXPECT_LT(collapsed.min_range, 0.05);
  EXPECT_LT(collapsed.min_entropy, kept.min_entropy - 3.0);
}

// Consistent innovations (nu ~ N(0, S)) inflate only on the rare 3-sigma excursions of their
// average; innovations twice as wide as predicted inflate the predicted azimuth variance by the
// factor that explains them, (4 S - R) / P_zz, on average; a mean drift of the lateral angle
// asks for a bearing walk of its size.
TEST(ModelMismatch, InnovationStatisticsInflateOnlyWhatTheyShow) {
  const double pzz = 1e-4, r = 3e-4, s = pzz + r;
  constexpr int kWindows = 4000;
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;

  InnovationConsistency consistent(20.0, 100.0);
  int inflated = 0, walked = 0;
  for (int k = 0; k < kWindows; ++k) {
    consistent.beginWindow();
    consistent.addPair(1.0, std::sqrt(s) * n01(rng), s, r, true);
    consistent.endWindow();
    inflated += consistent.inflation() > 1.0;
    walked += consistent.bearingWalkVariance() > 0.0;
  }
  EXPECT_LT(inflated, kWindows / 100);
  EXPECT_LT(walked, kWindows / 100);

  InnovationConsistency wide(20.0, 100.0);
  double sum = 0.0;
  for (int k = 0; k < kWindows; ++k) {
    wide.beginWindow();
    wide.addPair(1.0, 2.0 * std::sqrt(s) * n01(rng), s, r, true);
    wide.endWindow();
    if (k >= 100) sum += wide.inflation();
  }
  EXPECT_NEAR(sum / (kWindows - 100), (4.0 * s - r) / pzz, 0.1 * (4.0 * s - r) / pzz);

  // A drift of +1 S^(1/2) per window in the lateral sense: a front hypothesis sees +nu, a back
  // one -nu. Half the weight on each side must not cancel it.
  InnovationConsistency drift(20.0, 100.0);
  for (int k = 0; k < 200; ++k) {
    drift.beginWindow();
    drift.addPair(0.5, std::sqrt(s) * (1.0 + 0.1 * n01(rng)), s, r, true);
    drift.addPair(0.5, -std::sqrt(s) * (1.0 + 0.1 * n01(rng)), s, r, false);
    drift.endWindow();
  }
  EXPECT_NEAR(drift.bearingWalkVariance(), s, 0.25 * s);
}

namespace {

// Weight in front of the interaural axis.
double frontWeight(const GmSrUkf& filter) {
  double w = 0.0;
  for (const Hypothesis& h : filter.hypotheses()) w += h.gaussian.mean.x() > 0.0 ? h.weight : 0.0;
  return w;
}

// Front/back resolved on the wrong side, as after a talker above the ears crossed the interaural
// axis: every hypothesis behind (100 deg), the source in front (80 deg) and the head turning at
// 15 deg/s. The measurements' mirror branch, which the hypotheses follow, moves against the
// rotation. Returns the filter after 4 s.
GmSrUkf wrongSideUnderRotation(const FilterParams& fp) {
  GmSrUkf filter(fp);
  Mixture behind;
  const Eigen::Vector2d dir(std::cos(deg2rad(100.0)), std::sin(deg2rad(100.0)));
  const Eigen::Vector2d tangent(-dir.y(), dir.x());
  for (double r : {1.0, 1.5, 2.0, 3.0}) {
    Hypothesis h;
    h.weight = 0.25;
    h.gaussian.mean = r * dir;
    h.gaussian.cov = 0.09 * dir * dir.transpose() + std::pow(r * deg2rad(2.0), 2) * tangent * tangent.transpose();
    behind.push_back(h);
  }
  filter.initialise(behind);
  const double turn = deg2rad(0.75);
  for (int k = 1; k <= 80; ++k) {
    filter.predict(Pose2{0.0, 0.0, turn}, 0.05);
    filter.update(frontBackPair(deg2rad(80.0) - k * turn, 2.0));
  }
  return filter;
}

}  // namespace

TEST(ModelMismatch, ALateralDriftAgainstTheMotionReopensFrontBack) {
  FilterParams fp;
  const GmSrUkf reopened = wrongSideUnderRotation(fp);
  EXPECT_GT(frontWeight(reopened), 0.99);
  const Eigen::Vector2d m = reopened.momentMatched().mean;
  EXPECT_NEAR(rad2deg(std::atan2(m.y(), m.x())), 80.0 - 60.0, 3.0);

  fp.max_inflation = 1.0;  // no adaptation: the filter stays behind, following the mirror branch
  EXPECT_LT(frontWeight(wrongSideUnderRotation(fp)), 0.01);
}
