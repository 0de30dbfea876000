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

binloc_msgs::Posterior samplePosterior() {
  binloc_msgs::Posterior p;
  p.header.stamp = ros::Time(12, 345);
  p.header.frame_id = "head";
  p.initialised = true;
  for (int i = 0; i < 3; ++i) {
    binloc_msgs::Hypothesis h;
    h.weight = 0.2 * (i + 1);
    h.mean = {{1.0 + i, -0.5 * i}};
    h.covariance = {{0.1, 0.01 * i, 0.01 * i, 0.2}};
    p.hypotheses.push_back(h);
  }
  p.mean = {{1.5, -0.25}};
  p.covariance = {{0.3, 0.02, 0.02, 0.4}};
  p.entropy = 1.234;
  p.azimuth = -0.1651;
  p.range = 1.52;
  p.most_probable = 2;
  p.front_back_resolved = true;
  return p;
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
  ASSERT_EQ(q.hypotheses.size(), 3u);
  EXPECT_EQ(q.hypotheses[2].weight, p.hypotheses[2].weight);
  EXPECT_EQ(q.hypotheses[1].covariance, p.hypotheses[1].covariance);
  EXPECT_EQ(q.mean, p.mean);
  EXPECT_EQ(q.covariance, p.covariance);
  EXPECT_EQ(q.entropy, p.entropy);
  EXPECT_EQ(q.most_probable, 2u);
  EXPECT_TRUE(q.front_back_resolved);

  binloc_msgs::LocalizeResult r;
  r.estimate = p;
  r.success = false;
  r.exception = "e_no_audio";
  r.detail = "no audio for 0.5 s";
  const auto s = rosRoundTrip(r);
  EXPECT_EQ(s.exception, "e_no_audio");
  EXPECT_EQ(s.detail, r.detail);
  EXPECT_EQ(s.estimate.hypotheses.size(), 3u);

  binloc_msgs::SetStrategy::Request req;
  req.strategy = "info_horizon";
  EXPECT_EQ(rosRoundTrip(req).strategy, "info_horizon");
}

TEST(LcmRoundTrip, Posterior) {
  binloc_lcm::posterior_t p;
  p.utime = 1700000000123456;
  p.initialised = true;
  p.hypothesis_count = 2;
  p.weight = {0.7, 0.3};
  p.mean_x = {1.0, -1.0};
  p.mean_y = {0.5, 0.5};
  p.cov = {{0.1, 0.0, 0.0, 0.1}, {0.2, 0.01, 0.01, 0.3}};
  p.mean[0] = 0.4; p.mean[1] = 0.5;
  for (int i = 0; i < 4; ++i) p.covariance[i] = 0.1 * i;
  p.entropy = 0.9;
  p.azimuth = 0.89;
  p.range = 0.64;
  p.front_back_resolved = false;
  const auto q = lcmRoundTrip(p);
  EXPECT_EQ(q.utime, p.utime);
  EXPECT_EQ(q.hypothesis_count, 2);
  EXPECT_EQ(q.weight, p.weight);
  EXPECT_EQ(q.mean_x, p.mean_x);
  EXPECT_EQ(q.cov, p.cov);
  EXPECT_EQ(q.mean[1], 0.5);
  EXPECT_EQ(q.covariance[3], p.covariance[3]);
  EXPECT_EQ(q.entropy, 0.9);
  EXPECT_FALSE(q.front_back_resolved);
}

TEST(LcmRoundTrip, CommandAndNeck) {
  binloc_lcm::motion_command_t c;
  c.utime = 5;
  c.base_vx = 0.1; c.base_vy = -0.2; c.base_wz = 0.3;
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
  n.utime = 6; n.joint_count = 1; n.name = {"neck_joint"}; n.position = {0.5}; n.velocity = {-0.1};
  n.drive_state = "OPERATION_ENABLED"; n.fault = false;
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
  n.utime = 6; n.joint_count = 1; n.name = {"neck_joint"}; n.position = {0.5}; n.velocity = {-0.1};
  n.drive_state = "FAULT"; n.fault = true;
  std::vector<uint8_t> buffer(n.getEncodedSize());
  n.encode(buffer.data(), 0, buffer.size());
  binloc_lcm::neck_state_t out;
  EXPECT_LT(out.decode(buffer.data(), 0, buffer.size() - 3), 0);
}
