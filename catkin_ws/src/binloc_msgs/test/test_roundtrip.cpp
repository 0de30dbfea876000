// Serialisation round trips: every ROS message and the LCM types survive encode/decode intact.
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <binloc_msgs/AzimuthLikelihood.h>
#include <binloc_msgs/BinauralAudio.h>
#include <binloc_msgs/LocalizeAction.h>
#include <binloc_msgs/NeckCommand.h>
#include <binloc_msgs/Posterior.h>
#include <binloc_msgs/SetStrategy.h>

#include <binloc_lcm/motion_command_t.hpp>
#include <binloc_lcm/neck_state_t.hpp>
#include <binloc_lcm/posterior_t.hpp>

#include <vector>

namespace {

template <typename M>
M rosRoundTrip(const M& in) {
  const uint32_t n = ros::serialization::serializationLength(in);
  std::vector<uint8_t> buffer(n);
  ros::serialization::OStream out(buffer.data(), n);
  ros::serialization::serialize(out, in);
  EXPECT_EQ(out.getLength(), 0u) << "serialisationLength disagrees with serialize";
  M result;
  ros::serialization::IStream is(buffer.data(), n);
  ros::serialization::deserialize(is, result);
  return result;
}

template <typename T>
T lcmRoundTrip(const T& in) {
  const int n = in.getEncodedSize();
  std::vector<uint8_t> buffer(n);
  EXPECT_EQ(in.encode(buffer.data(), 0, n), n);
  T out;
  EXPECT_EQ(out.decode(buffer.data(), 0, n), n);
  return out;
}

// Two tracks of different lengths, so that a mix-up of their arrays shows; the second id is the
// largest a uint32 holds.
binloc_msgs::Track sampleTrack(uint32_t id, int hypotheses, double offset) {
  binloc_msgs::Track t;
  t.id = id;
  t.initialised = true;
  for (int i = 0; i < hypotheses; ++i) {
    binloc_msgs::Hypothesis h;
    h.weight = 0.2 * (i + 1) + offset;
    h.mean = {{1.0 + i + offset, -0.5 * i}};
    h.covariance = {{0.1, 0.01 * i, 0.01 * i, 0.2 + offset}};
    t.hypotheses.push_back(h);
  }
  t.mean = {{1.5 + offset, -0.25}};
  t.covariance = {{0.3, 0.02, 0.02, 0.4 + offset}};
  t.entropy = 1.234 + offset;
  t.azimuth = -0.1651;
  t.range = 1.52 + offset;
  t.most_probable = static_cast<uint32_t>(hypotheses - 1);
  t.front_back_resolved = offset == 0.0;
  return t;
}

binloc_msgs::Posterior samplePosterior() {
  binloc_msgs::Posterior p;
  p.header.stamp = ros::Time(12, 345);
  p.header.frame_id = "head";
  p.tracks = {sampleTrack(1, 3, 0.0), sampleTrack(4294967295u, 1, 0.5)};
  return p;
}

void expectSameTrack(const binloc_msgs::Track& q, const binloc_msgs::Track& p) {
  EXPECT_EQ(q.id, p.id);
  EXPECT_EQ(q.initialised, p.initialised);
  ASSERT_EQ(q.hypotheses.size(), p.hypotheses.size());
  for (std::size_t i = 0; i < p.hypotheses.size(); ++i) {
    EXPECT_EQ(q.hypotheses[i].weight, p.hypotheses[i].weight);
    EXPECT_EQ(q.hypotheses[i].mean, p.hypotheses[i].mean);
    EXPECT_EQ(q.hypotheses[i].covariance, p.hypotheses[i].covariance);
  }
  EXPECT_EQ(q.mean, p.mean);
  EXPECT_EQ(q.covariance, p.covariance);
  EXPECT_EQ(q.entropy, p.entropy);
  EXPECT_EQ(q.azimuth, p.azimuth);
  EXPECT_EQ(q.range, p.range);
  EXPECT_EQ(q.most_probable, p.most_probable);
  EXPECT_EQ(q.front_back_resolved, p.front_back_resolved);
}

}  // namespace

TEST(RosRoundTrip, BinauralAudio) {
  binloc_msgs::BinauralAudio a;
  a.header.stamp = ros::Time(1, 2);
  a.header.frame_id = "head";
  a.sample_rate = 44100.0;
  a.channel_count = 2;
  a.channel_names = {"left", "right"};
  a.first_sample_index = (1ull << 40) + 7;  // beyond 32 bits: the field must be 64-bit
  a.xrun_count = 3;
  a.samples = {0.5f, -0.5f, 1.0f, -1.0f, 1e-7f, 0.0f};
  const auto b = rosRoundTrip(a);
  EXPECT_EQ(b.header.stamp, a.header.stamp);
  EXPECT_EQ(b.header.frame_id, "head");
  EXPECT_EQ(b.sample_rate, 44100.0);
  EXPECT_EQ(b.channel_count, 2u);
  EXPECT_EQ(b.channel_names, a.channel_names);
  EXPECT_EQ(b.first_sample_index, a.first_sample_index);
  EXPECT_EQ(b.xrun_count, 3u);
  EXPECT_EQ(b.samples, a.samples);
}

TEST(RosRoundTrip, AzimuthLikelihood) {
  binloc_msgs::AzimuthLikelihood l;
  l.azimuth = {-1.0, 0.0, 1.0};
  l.log_likelihood = {-3.0, 0.0, -2.0};
  l.best_azimuth = 0.01;
  l.peak_azimuth = {0.01, 3.1};
  l.peak_log_likelihood = {0.0, -0.7};
  l.active = true;
  l.statistic = 42.0;
  l.threshold = 30.0;
  l.noise_variance = 1e-6;
  const auto m = rosRoundTrip(l);
  EXPECT_EQ(m.azimuth, l.azimuth);
  EXPECT_EQ(m.log_likelihood, l.log_likelihood);
  EXPECT_EQ(m.peak_azimuth, l.peak_azimuth);
  EXPECT_EQ(m.peak_log_likelihood, l.peak_log_likelihood);
  EXPECT_TRUE(m.active);
  EXPECT_EQ(m.statistic, 42.0);
  EXPECT_EQ(m.threshold, 30.0);
  EXPECT_EQ(m.noise_variance, 1e-6);
}

TEST(RosRoundTrip, PosteriorAndAction) {
  const auto p = samplePosterior();
  const auto q = rosRoundTrip(p);
  EXPECT_EQ(q.header.stamp, p.header.stamp);
  ASSERT_EQ(q.tracks.size(), 2u);
  expectSameTrack(q.tracks[0], p.tracks[0]);
  expectSameTrack(q.tracks[1], p.tracks[1]);

  binloc_msgs::LocalizeResult r;
  r.estimate = p;
  r.success = false;
  r.exception = "e_no_audio";
  r.detail = "no audio for 0.5 s";
  const auto s = rosRoundTrip(r);
  EXPECT_EQ(s.exception, "e_no_audio");
  EXPECT_EQ(s.detail, r.detail);
  ASSERT_EQ(s.estimate.tracks.size(), 2u);
  expectSameTrack(s.estimate.tracks[1], p.tracks[1]);

  binloc_msgs::LocalizeFeedback f;
  f.entropy = 1.734;
  f.estimate = p;
  const auto g = rosRoundTrip(f);
  EXPECT_EQ(g.entropy, 1.734);
  ASSERT_EQ(g.estimate.tracks.size(), 2u);
  expectSameTrack(g.estimate.tracks[0], p.tracks[0]);

  binloc_msgs::SetStrategy::Request req;
  req.strategy = "info_horizon";
  EXPECT_EQ(rosRoundTrip(req).strategy, "info_horizon");
}

TEST(LcmRoundTrip, Posterior) {
  binloc_lcm::track_t a;
  a.id = 4294967295;  // the largest Track id: int64 holds it
  a.initialised = true;
  a.hypothesis_count = 2;
  a.weight = {0.7, 0.3};
  a.mean_x = {1.0, -1.0};
  a.mean_y = {0.5, 0.5};
  a.cov = {{0.1, 0.0, 0.0, 0.1}, {0.2, 0.01, 0.01, 0.3}};
  a.mean[0] = 0.4;
  a.mean[1] = 0.5;
  for (int i = 0; i < 4; ++i) a.covariance[i] = 0.1 * i;
  a.entropy = 0.9;
  a.azimuth = 0.89;
  a.range = 0.64;
  a.most_probable = 0;
  a.front_back_resolved = false;
  binloc_lcm::track_t b;  // uninitialised, no hypotheses
  b.id = 2;
  b.initialised = false;
  b.hypothesis_count = 0;
  b.mean[0] = b.mean[1] = 0.0;
  for (double& c : b.covariance) c = 0.0;
  b.entropy = b.azimuth = b.range = 0.0;
  b.most_probable = 0;
  b.front_back_resolved = false;
  binloc_lcm::posterior_t p;
  p.utime = 1700000000123456;
  p.track_count = 2;
  p.tracks = {a, b};
  const auto q = lcmRoundTrip(p);
  EXPECT_EQ(q.utime, p.utime);
  ASSERT_EQ(q.track_count, 2);
  ASSERT_EQ(q.tracks.size(), 2u);
  const binloc_lcm::track_t& qa = q.tracks[0];
  EXPECT_EQ(qa.id, 4294967295);
  EXPECT_TRUE(qa.initialised);
  EXPECT_EQ(qa.hypothesis_count, 2);
  EXPECT_EQ(qa.weight, a.weight);
  EXPECT_EQ(qa.mean_x, a.mean_x);
  EXPECT_EQ(qa.mean_y, a.mean_y);
  EXPECT_EQ(qa.cov, a.cov);
  EXPECT_EQ(qa.mean[1], 0.5);
  EXPECT_EQ(qa.covariance[3], a.covariance[3]);
  EXPECT_EQ(qa.entropy, 0.9);
  EXPECT_EQ(qa.azimuth, 0.89);
  EXPECT_EQ(qa.range, 0.64);
  EXPECT_FALSE(qa.front_back_resolved);
  EXPECT_EQ(q.tracks[1].id, 2);
  EXPECT_FALSE(q.tracks[1].initialised);
  EXPECT_EQ(q.tracks[1].hypothesis_count, 0);
}

TEST(LcmRoundTrip, CommandAndNeck) {
  binloc_lcm::motion_command_t c;
  c.utime = 5;
  c.base_vx = 0.1;
  c.base_vy = -0.2;
  c.base_wz = 0.3;
  c.joint_count = 2;
  c.joint_name = {"pan", "tilt"};
  c.joint_velocity = {-0.4, 0.0};
  c.strategy = "info_gradient";
  const auto d = lcmRoundTrip(c);
  EXPECT_EQ(d.base_vy, -0.2);
  EXPECT_EQ(d.joint_name, c.joint_name);
  EXPECT_EQ(d.joint_velocity, c.joint_velocity);
  EXPECT_EQ(d.strategy, "info_gradient");

  binloc_lcm::neck_state_t n;
  n.utime = 6;
  n.joint_count = 1;
  n.name = {"neck_joint"};
  n.position = {0.5};
  n.velocity = {-0.1};
  n.drive_state = "OPERATION_ENABLED";
  n.fault = false;
  const auto m = lcmRoundTrip(n);
  EXPECT_EQ(m.name, n.name);
  EXPECT_EQ(m.position, n.position);
  EXPECT_EQ(m.drive_state, "OPERATION_ENABLED");
}

TEST(RosRoundTrip, NeckCommandCarriesOneEntryPerJoint) {
  binloc_msgs::NeckCommand c;
  c.header.stamp = ros::Time(3, 4);
  c.name = {"pan", "tilt"};
  c.mode = {binloc_msgs::NeckCommand::VELOCITY, binloc_msgs::NeckCommand::POSITION};
  c.velocity = {0.25, 0.0};
  c.position = {0.0, -0.3};
  const auto d = rosRoundTrip(c);
  EXPECT_EQ(d.header.stamp, c.header.stamp);
  EXPECT_EQ(d.name, c.name);
  EXPECT_EQ(d.mode, c.mode);
  EXPECT_EQ(d.velocity, c.velocity);
  EXPECT_EQ(d.position, c.position);
}

TEST(LcmRoundTrip, TruncatedBufferIsRejected) {
  binloc_lcm::neck_state_t n;
  n.utime = 6;
  n.joint_count = 1;
  n.name = {"neck_joint"};
  n.position = {0.5};
  n.velocity = {-0.1};
  n.drive_state = "FAULT";
  n.fault = true;
  std::vector<uint8_t> buffer(n.getEncodedSize());
  n.encode(buffer.data(), 0, buffer.size());
  binloc_lcm::neck_state_t out;
  EXPECT_LT(out.decode(buffer.data(), 0, buffer.size() - 3), 0);
}
