// The posterior port's tracks: how the filter's mixture becomes a track (writeTrack, against
// the mixture's moments computed here), which numbers allFinite() checks, and the Localize
// goal's measure over several tracks (goalEntropy).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "binloc/component/ports.h"
#include "binloc/component/track_port.h"

using namespace binloc;
using namespace binloc::component;

namespace {

Hypothesis hypothesis(double weight, double x, double y, double sxx, double sxy, double syy) {
  Hypothesis h;
  h.weight = weight;
  h.gaussian.mean = Eigen::Vector2d(x, y);
  h.gaussian.cov << sxx, sxy, sxy, syy;
  return h;
}

TrackValue initialisedTrack(double entropy) {
  TrackValue t;
  t.id = kSingleTrackId;
  t.initialised = true;
  t.count = 1;
  t.hypotheses[0].weight = 1.0;
  t.entropy = entropy;
  return t;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST(WriteTrack, GivesTheHypothesesHeaviestFirstAndTheMixturesMoments) {
  GmSrUkf filter(FilterParams{});
  const Hypothesis light = hypothesis(0.25, 2.0, 1.0, 0.5, 0.1, 0.3),
                   heavy = hypothesis(0.75, -1.0, 1.5, 0.2, 0.0, 0.2);
  filter.initialise({light, heavy});
  std::array<int, kMaxHypotheses> order{};
  TrackValue track;
  track.id = 7;
  writeTrack(filter, 0.01, order, &track);

  EXPECT_EQ(track.id, 7u) << "the id is the caller's";
  ASSERT_TRUE(track.initialised);
  ASSERT_EQ(track.count, 2u);
  EXPECT_EQ(track.most_probable, 0u);
  EXPECT_DOUBLE_EQ(track.hypotheses[0].weight, 0.75);
  EXPECT_DOUBLE_EQ(track.hypotheses[0].mean[0], -1.0);
  EXPECT_DOUBLE_EQ(track.hypotheses[1].weight, 0.25);
  const double light_cov[4] = {0.5, 0.1, 0.1, 0.3};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(track.hypotheses[1].cov[k], light_cov[k], 1e-15) << k;
  // Moments of the mixture: mean sum w m, covariance sum w (P + (m - mean)(m - mean)^T).
  const double mx = 0.25 * 2.0 + 0.75 * -1.0, my = 0.25 * 1.0 + 0.75 * 1.5;
  const double dx1 = 2.0 - mx, dy1 = 1.0 - my, dx2 = -1.0 - mx, dy2 = 1.5 - my;
  const double cxx = 0.25 * (0.5 + dx1 * dx1) + 0.75 * (0.2 + dx2 * dx2);
  const double cxy = 0.25 * (0.1 + dx1 * dy1) + 0.75 * (0.0 + dx2 * dy2);
  const double cyy = 0.25 * (0.3 + dy1 * dy1) + 0.75 * (0.2 + dy2 * dy2);
  EXPECT_NEAR(track.mean[0], mx, 1e-12);
  EXPECT_NEAR(track.mean[1], my, 1e-12);
  EXPECT_NEAR(track.cov[0], cxx, 1e-12);
  EXPECT_NEAR(track.cov[1], cxy, 1e-12);
  EXPECT_NEAR(track.cov[2], cxy, 1e-12);
  EXPECT_NEAR(track.cov[3], cyy, 1e-12);
  EXPECT_NEAR(track.entropy, 1.0 + std::log(2.0 * M_PI) + 0.5 * std::log(cxx * cyy - cxy * cxy), 1e-12);
  EXPECT_NEAR(track.azimuth, std::atan2(my, mx), 1e-12);
  EXPECT_NEAR(track.range, std::hypot(mx, my), 1e-12);
  EXPECT_FALSE(track.front_back_resolved) << "a quarter of the weight is in front, the heaviest behind";
}

TEST(WriteTrack, FrontBackIsResolvedWhenTheFarSideWeighsLessThanTheLimit) {
  GmSrUkf filter(FilterParams{});
  filter.initialise({hypothesis(0.995, 1.0, 1.0, 0.1, 0.0, 0.1), hypothesis(0.005, -1.0, 1.0, 0.1, 0.0, 0.1)});
  std::array<int, kMaxHypotheses> order{};
  TrackValue track;
  writeTrack(filter, 0.01, order, &track);
  EXPECT_TRUE(track.front_back_resolved);
  writeTrack(filter, 0.005, order, &track);
  EXPECT_FALSE(track.front_back_resolved) << "0.005 on the far side is not under 0.005";
}

TEST(WriteTrack, AnUninitialisedFilterClearsTheNumbersOfAnOlderStep) {
  GmSrUkf filter(FilterParams{});
  filter.initialise({hypothesis(1.0, 2.0, 1.0, 0.5, 0.1, 0.3)});
  std::array<int, kMaxHypotheses> order{};
  TrackValue track;
  writeTrack(filter, 0.01, order, &track);
  ASSERT_TRUE(track.initialised);
  filter.reset();
  writeTrack(filter, 0.01, order, &track);
  EXPECT_FALSE(track.initialised);
  EXPECT_EQ(track.count, 0u);
  EXPECT_EQ(track.mean[0], 0.0);
  EXPECT_EQ(track.cov[3], 0.0);
  EXPECT_EQ(track.entropy, 0.0);
  EXPECT_EQ(track.range, 0.0);
  EXPECT_FALSE(track.front_back_resolved);
}

TEST(PosteriorPort, AllFiniteLooksAtEveryTrackAndTheHeadPose) {
  PosteriorPort port;
  port.track_count = 2;
  port.tracks[0] = initialisedTrack(1.0);
  port.tracks[1] = initialisedTrack(2.0);
  EXPECT_TRUE(allFinite(port));
  port.tracks[1].hypotheses[0].cov[2] = kNaN;
  EXPECT_FALSE(allFinite(port)) << "a hypothesis of the second track";
  port.track_count = 1;
  EXPECT_TRUE(allFinite(port)) << "numbers past track_count are not published";
  port.tracks[0].azimuth = kInf;
  EXPECT_FALSE(allFinite(port));
  port.tracks[0].azimuth = 0.0;
  port.head_in_odom.yaw = kNaN;
  EXPECT_FALSE(allFinite(port));
}

TEST(PosteriorPort, TheGoalEntropyIsTheLargestOfTheTracksAndUnknownWithoutOne) {
  PosteriorPort port;
  EXPECT_EQ(goalEntropy(port), kInf) << "no track: nothing is certain";
  port.track_count = 1;
  port.tracks[0] = initialisedTrack(-3.0);
  EXPECT_EQ(goalEntropy(port), -3.0) << "one track: its entropy, as the single-source goal had it";
  port.track_count = 3;
  port.tracks[1] = initialisedTrack(-1.5);
  port.tracks[2] = initialisedTrack(-4.0);
  EXPECT_EQ(goalEntropy(port), -1.5) << "every track must be certain: the least certain decides";
  port.tracks[2].initialised = false;
  EXPECT_EQ(goalEntropy(port), kInf) << "an uninitialised track is not certain";
  port.tracks[2] = initialisedTrack(kNaN);
  EXPECT_EQ(goalEntropy(port), kInf) << "nor is one whose entropy is not a number";
}
