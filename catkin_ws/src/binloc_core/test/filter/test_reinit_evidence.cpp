// The re-initialisation needs evidence of a source elsewhere (issue 18): scripted likelihood
// sequences against the filter's outlier and re-initialisation counts, which must be exact.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/filter/reinit_evidence.h"
#include "binloc/rt/angles.h"

using namespace binloc;

namespace {

constexpr double kDt = 0.05;  // 20 Hz

// The front/back pair of peaks of a static source at `deg`.
LikelihoodMixture frontBackPair(double deg, double sigma_deg = 3.0) {
  LikelihoodMixture lik;
  lik.add({deg2rad(deg), deg2rad(sigma_deg), 0.5});
  lik.add({frontBackMirror(deg2rad(deg)), deg2rad(sigma_deg), 0.5});
  return lik;
}

// A filter converged on a source at 40 deg (and its mirror, 140 deg: the head is still).
GmSrUkf convergedAt40(const FilterParams& fp) {
  GmSrUkf filter(fp);
  for (int i = 0; i < 40; ++i) {
    filter.predict(Pose2{}, kDt);
    filter.update(frontBackPair(40.0));
  }
  return filter;
}

}  // namespace

// Noise false alarms and a silent source's leftovers: peaks scattered away from the source, far
// outside the gate, one window in two. None agrees with four others within the tolerance (nor
// with their mirrors), so the filter keeps its estimate; every one is counted as an outlier.
TEST(ReinitEvidence, ScatteredSpuriousDetectionsDoNotReinitialise) {
  const FilterParams fp;
  GmSrUkf filter = convergedAt40(fp);
  const Gaussian2 before = filter.momentMatched();
  // Lateral angles (the mirror-free part of a bearing) 13 deg apart, visited in turn, every one
  // more than 30 deg from the source's.
  const std::vector<double> scattered = {-88.0, 3.0, -49.0, 75.0, -23.0, -75.0, -10.0, 88.0, -36.0, -62.0};
  int spurious = 0;
  for (int k = 0; k < 200; ++k) {
    filter.predict(Pose2{}, kDt);
    if (k % 2 == 0) {
      filter.update(frontBackPair(scattered[(k / 2) % scattered.size()]));
      ++spurious;
    }
  }
  EXPECT_EQ(filter.health().outlier_windows, static_cast<std::uint64_t>(spurious));
  EXPECT_EQ(filter.health().reinitialisations, 0u);
  EXPECT_NEAR((filter.momentMatched().mean - before.mean).norm(), 0.0, 1e-12);
}

// A source that is really elsewhere: consistent detections of one new position re-initialise
// the filter at exactly the reinit_after_outliers-th, along the new bearing and its mirror.
TEST(ReinitEvidence, ConsistentDetectionsReinitialiseAfterTheStatedNumber) {
  FilterParams fp;
  fp.reinit_after_outliers = 7;
  GmSrUkf filter = convergedAt40(fp);
  for (int i = 1; i <= fp.reinit_after_outliers; ++i) {
    filter.predict(Pose2{}, kDt);
    filter.update(frontBackPair(-60.0 + 0.5 * (i % 3), 2.0));  // within the tolerance of each other
    EXPECT_EQ(filter.health().outlier_windows, static_cast<std::uint64_t>(i));
    EXPECT_EQ(filter.health().reinitialisations, i < fp.reinit_after_outliers ? 0u : 1u) << i;
  }
  ASSERT_EQ(filter.hypotheses().size(), static_cast<size_t>(2 * fp.range_count));
  for (const Hypothesis& h : filter.hypotheses()) {
    const double b = rad2deg(std::atan2(h.gaussian.mean.y(), h.gaussian.mean.x()));
    EXPECT_TRUE(std::abs(b - (-59.5)) < 1e-6 || std::abs(b - (-120.5)) < 1e-6) << b;
  }
}

// The agreeing detections must come within reinit_window: spread over a longer time (a source
// heard now and then, or a recurring reflection) they never complete the evidence.
TEST(ReinitEvidence, DetectionsSpreadBeyondTheWindowDoNotReinitialise) {
  const FilterParams fp;
  GmSrUkf filter = convergedAt40(fp);
  const int steps_between = static_cast<int>(std::ceil(fp.reinit_window / kDt / (fp.reinit_after_outliers - 1))) + 1;
  for (int i = 0; i < 4 * fp.reinit_after_outliers; ++i) {
    for (int k = 0; k < steps_between; ++k) filter.predict(Pose2{}, kDt);
    filter.update(frontBackPair(-60.0));
  }
  EXPECT_EQ(filter.health().outlier_windows, static_cast<std::uint64_t>(4 * fp.reinit_after_outliers));
  EXPECT_EQ(filter.health().reinitialisations, 0u);
}

// A window the hypotheses explain says the tracked source is still there: the evidence gathered
// so far is dropped, and only a run of reinit_after_outliers agreeing detections counts.
TEST(ReinitEvidence, AnAssimilatedWindowClearsTheEvidence) {
  const FilterParams fp;
  GmSrUkf filter = convergedAt40(fp);
  for (int round = 0; round < 5; ++round) {
    for (int i = 0; i + 1 < fp.reinit_after_outliers; ++i) {
      filter.predict(Pose2{}, kDt);
      filter.update(frontBackPair(-60.0));
    }
    filter.predict(Pose2{}, kDt);
    filter.update(frontBackPair(40.0));
  }
  EXPECT_EQ(filter.health().outlier_windows, static_cast<std::uint64_t>(5 * (fp.reinit_after_outliers - 1)));
  EXPECT_EQ(filter.health().reinitialisations, 0u);
}

// The detections are compared in the current head frame: a new source static in the world,
// heard while the head turns, agrees with itself although its bearing changes window by window
// by more than the tolerance over the run.
TEST(ReinitEvidence, DetectionsAgreeAcrossAHeadRotation) {
  const FilterParams fp;
  ReinitEvidence evidence(fp.reinit_after_outliers, fp.reinit_window, fp.reinit_tolerance, 1.5);
  const double turn = deg2rad(4.0);  // per window: 80 deg/s
  bool complete = false;
  int added = 0;
  for (int i = 0; i < fp.reinit_after_outliers && !complete; ++i) {
    if (i > 0) evidence.predict(Pose2{0.0, 0.0, turn}, kDt);
    LikelihoodMixture lik;
    lik.add({deg2rad(-60.0) - i * turn, deg2rad(2.0), 1.0});
    complete = evidence.add(lik);
    ++added;
  }
  EXPECT_TRUE(complete);
  EXPECT_EQ(added, fp.reinit_after_outliers);
  EXPECT_EQ(evidence.size(), 0);  // cleared once complete

  // Without the head's motion the same bearings are 16 deg apart: no evidence.
  ReinitEvidence unmoved(fp.reinit_after_outliers, fp.reinit_window, fp.reinit_tolerance, 1.5);
  for (int i = 0; i < fp.reinit_after_outliers; ++i) {
    LikelihoodMixture lik;
    lik.add({deg2rad(-60.0) - i * turn, deg2rad(2.0), 1.0});
    EXPECT_FALSE(unmoved.add(lik)) << i;
  }
}

TEST(ReinitEvidence, RefusesBadParameters) {
  FilterParams fp;
  fp.reinit_after_outliers = ReinitEvidence::kCapacity + 1;
  EXPECT_NE(fp.validate().find("reinit_after_outliers"), std::string::npos);
  fp = FilterParams{};
  fp.reinit_window = 0.0;
  EXPECT_NE(fp.validate().find("reinit_window"), std::string::npos);
  fp = FilterParams{};
  fp.reinit_tolerance = 0.0;
  EXPECT_NE(fp.validate().find("reinit_tolerance"), std::string::npos);
}
