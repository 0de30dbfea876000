// The posterior port in ROS and LCM terms (port_messages.h) with several tracks: each track
// becomes a binloc_msgs/Track and a binloc_lcm::track_t value for value, in order, with its id;
// the rviz picture draws every track's hypotheses under distinct ids and one estimate and text
// line per initialised track.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../../ros/port_messages.h"

using namespace binloc::component;

namespace {

// Track k (0-based) with k + 1 hypotheses and numbers that differ between tracks and fields.
TrackValue track(std::uint32_t id, std::size_t k, bool initialised) {
  TrackValue t;
  t.id = id;
  t.initialised = initialised;
  t.count = initialised ? k + 2 : 0;
  for (std::size_t i = 0; i < t.count; ++i) {
    HypothesisValue& h = t.hypotheses[i];
    h.weight = 1.0 / static_cast<double>(t.count);
    h.mean[0] = 1.0 + static_cast<double>(i) + 10.0 * static_cast<double>(k);
    h.mean[1] = -0.5 * static_cast<double>(i);
    const double c[4] = {0.1 + 0.01 * static_cast<double>(i), 0.02, 0.02, 0.3};
    std::copy(c, c + 4, h.cov);
  }
  t.mean[0] = 1.5 + static_cast<double>(k);
  t.mean[1] = -0.25;
  const double c[4] = {0.4, 0.05, 0.05, 0.6 + static_cast<double>(k)};
  std::copy(c, c + 4, t.cov);
  t.entropy = -2.0 + static_cast<double>(k);
  t.azimuth = 0.3 * static_cast<double>(k + 1);
  t.range = 1.7 + static_cast<double>(k);
  t.most_probable = k;
  t.front_back_resolved = k == 0;
  return t;
}

PosteriorPort threeTracks() {
  PosteriorPort port;
  port.header.seq = 42;
  port.header.stamp = 12.5;
  port.track_count = 3;
  port.tracks[0] = track(1, 0, true);
  port.tracks[1] = track(5, 1, true);
  port.tracks[2] = track(9, 2, false);
  return port;
}

}  // namespace

TEST(PortMessages, EachTrackBecomesARosTrackValueForValue) {
  const PosteriorPort port = threeTracks();
  binloc_msgs::Posterior msg;
  binloc_core::toMsg(port, "head", &msg);
  EXPECT_EQ(msg.header.seq, 42u);
  EXPECT_EQ(msg.header.stamp, ros::Time(12.5));
  EXPECT_EQ(msg.header.frame_id, "head");
  ASSERT_EQ(msg.tracks.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const TrackValue& p = port.tracks[k];
    const binloc_msgs::Track& m = msg.tracks[k];
    EXPECT_EQ(m.id, p.id);
    EXPECT_EQ(m.initialised, p.initialised);
    ASSERT_EQ(m.hypotheses.size(), p.count);
    for (std::size_t i = 0; i < p.count; ++i) {
      EXPECT_EQ(m.hypotheses[i].weight, p.hypotheses[i].weight);
      for (int j = 0; j < 2; ++j) EXPECT_EQ(m.hypotheses[i].mean[j], p.hypotheses[i].mean[j]);
      for (int j = 0; j < 4; ++j) EXPECT_EQ(m.hypotheses[i].covariance[j], p.hypotheses[i].cov[j]);
    }
    for (int j = 0; j < 2; ++j) EXPECT_EQ(m.mean[j], p.mean[j]);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(m.covariance[j], p.cov[j]);
    EXPECT_EQ(m.entropy, p.entropy);
    EXPECT_EQ(m.azimuth, p.azimuth);
    EXPECT_EQ(m.range, p.range);
    EXPECT_EQ(m.most_probable, p.most_probable);
    EXPECT_EQ(m.front_back_resolved, p.front_back_resolved);
  }
}

TEST(PortMessages, EachTrackBecomesAnLcmTrackValueForValue) {
  const PosteriorPort port = threeTracks();
  binloc_lcm::posterior_t msg;
  binloc_core::toLcm(port, &msg);
  EXPECT_EQ(msg.utime, 12500000);
  ASSERT_EQ(msg.track_count, 3);
  ASSERT_EQ(msg.tracks.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const TrackValue& p = port.tracks[k];
    const binloc_lcm::track_t& m = msg.tracks[k];
    EXPECT_EQ(m.id, static_cast<int64_t>(p.id));
    EXPECT_EQ(m.initialised, p.initialised);
    ASSERT_EQ(m.hypothesis_count, static_cast<int32_t>(p.count));
    ASSERT_EQ(m.weight.size(), p.count);
    for (std::size_t i = 0; i < p.count; ++i) {
      EXPECT_EQ(m.weight[i], p.hypotheses[i].weight);
      EXPECT_EQ(m.mean_x[i], p.hypotheses[i].mean[0]);
      EXPECT_EQ(m.mean_y[i], p.hypotheses[i].mean[1]);
      for (int j = 0; j < 4; ++j) EXPECT_EQ(m.cov[i][j], p.hypotheses[i].cov[j]);
    }
    for (int j = 0; j < 2; ++j) EXPECT_EQ(m.mean[j], p.mean[j]);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(m.covariance[j], p.cov[j]);
    EXPECT_EQ(m.entropy, p.entropy);
    EXPECT_EQ(m.azimuth, p.azimuth);
    EXPECT_EQ(m.range, p.range);
    EXPECT_EQ(m.most_probable, static_cast<int32_t>(p.most_probable));
    EXPECT_EQ(m.front_back_resolved, p.front_back_resolved);
  }
}

TEST(PortMessages, TheRvizPictureDrawsEveryTrackUnderDistinctIds) {
  const PosteriorPort port = threeTracks();
  const visualization_msgs::MarkerArray out = binloc_core::markers(port, binloc_core::Frames(), {});
  std::set<std::pair<std::string, int>> ids;
  int hypotheses = 0, estimates = 0;
  std::vector<std::string> texts;
  for (const visualization_msgs::Marker& m : out.markers) {
    if (m.action == visualization_msgs::Marker::DELETEALL) continue;
    EXPECT_TRUE(ids.insert({m.ns, m.id}).second) << "marker " << m.ns << " " << m.id << " twice";
    hypotheses += m.ns == "hypotheses";
    estimates += m.ns == "estimate";
    if (m.ns == "entropy") texts.push_back(m.text);
  }
  EXPECT_EQ(hypotheses, 2 + 3) << "every hypothesis of the two initialised tracks";
  EXPECT_EQ(estimates, 2) << "one estimate per initialised track";
  ASSERT_EQ(texts.size(), 2u);
  EXPECT_EQ(texts[0].rfind("track 1: h = -2.00 nats", 0), 0u) << texts[0];
  EXPECT_EQ(texts[1].rfind("track 5: h = -1.00 nats", 0), 0u) << texts[1];
}
