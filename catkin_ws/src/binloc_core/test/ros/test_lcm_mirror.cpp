// Rostest: the LCM mirror (channel BINLOC_POSTERIOR) carries the same posteriors as the ROS
// topic /binloc/posterior, track for track and value for value, matched by their stamp
// (utime = stamp in us).
// LCM runs on the test's private network namespace (LCM_DEFAULT_URL, scripts/in_netns.sh).
#include <binloc_lcm/posterior_t.hpp>
#include <binloc_msgs/Posterior.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <mutex>

namespace {

struct Received {
  std::mutex mutex;
  std::map<int64_t, binloc_msgs::Posterior> ros;
  std::map<int64_t, binloc_lcm::posterior_t> lcm;

  void onRos(const binloc_msgs::Posterior::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    ros[std::llround(msg->header.stamp.toSec() * 1e6)] = *msg;
  }
  void onLcm(const lcm::ReceiveBuffer*, const std::string&, const binloc_lcm::posterior_t* msg) {
    std::lock_guard<std::mutex> lock(mutex);
    lcm[msg->utime] = *msg;
  }
};

}  // namespace

TEST(LcmMirror, CarriesTheSamePosteriorsAsTheRosTopic) {
  lcm::LCM lcm;
  ASSERT_TRUE(lcm.good()) << "cannot open LCM (LCM_DEFAULT_URL="
                          << (getenv("LCM_DEFAULT_URL") ? getenv("LCM_DEFAULT_URL") : "") << ")";
  Received received;
  lcm.subscribe("BINLOC_POSTERIOR", &Received::onLcm, &received);
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe("/binloc/posterior", 100, &Received::onRos, &received);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  // The component loads its HRTF first: wait for its first posterior, then compare 4 s of them.
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(30.0);
  for (bool started = false; !started && ros::WallTime::now() < give_up;) {
    lcm.handleTimeout(50);
    std::lock_guard<std::mutex> lock(received.mutex);
    started = !received.ros.empty();
  }
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(4.0);
  while (ros::WallTime::now() < end) lcm.handleTimeout(50);

  std::lock_guard<std::mutex> lock(received.mutex);
  int matched = 0, initialised = 0;
  for (const auto& entry : received.lcm) {
    const auto ros_msg = received.ros.find(entry.first);
    if (ros_msg == received.ros.end()) continue;
    ++matched;
    const binloc_lcm::posterior_t& l = entry.second;
    const binloc_msgs::Posterior& r = ros_msg->second;
    ASSERT_EQ(static_cast<size_t>(l.track_count), r.tracks.size());
    ASSERT_EQ(r.tracks.size(), 1u) << "the filter makes one track";
    for (size_t t = 0; t < r.tracks.size(); ++t) {
      const binloc_lcm::track_t& lt = l.tracks[t];
      const binloc_msgs::Track& rt = r.tracks[t];
      EXPECT_EQ(lt.id, static_cast<int64_t>(rt.id));
      ASSERT_EQ(lt.initialised, rt.initialised);
      ASSERT_EQ(static_cast<size_t>(lt.hypothesis_count), rt.hypotheses.size());
      initialised += rt.initialised;
      EXPECT_EQ(lt.entropy, rt.entropy);
      EXPECT_EQ(lt.azimuth, rt.azimuth);
      EXPECT_EQ(lt.range, rt.range);
      EXPECT_EQ(lt.most_probable, static_cast<int32_t>(rt.most_probable));
      EXPECT_EQ(lt.front_back_resolved, rt.front_back_resolved);
      for (int k = 0; k < 2; ++k) EXPECT_EQ(lt.mean[k], rt.mean[k]);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(lt.covariance[k], rt.covariance[k]);
      for (size_t i = 0; i < rt.hypotheses.size(); ++i) {
        EXPECT_EQ(lt.weight[i], rt.hypotheses[i].weight);
        EXPECT_EQ(lt.mean_x[i], rt.hypotheses[i].mean[0]);
        EXPECT_EQ(lt.mean_y[i], rt.hypotheses[i].mean[1]);
        for (int k = 0; k < 4; ++k) EXPECT_EQ(lt.cov[i][k], rt.hypotheses[i].covariance[k]);
      }
    }
  }
  // About 80 steps in 4 s at 20 Hz; all but those published before a subscription connected
  // arrive on both sides.
  EXPECT_GE(matched, 50) << received.lcm.size() << " on LCM, " << received.ros.size() << " on ROS";
  EXPECT_GE(matched, static_cast<int>(0.9 * received.lcm.size()));
  EXPECT_GE(initialised, 20);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_lcm_mirror");
  return RUN_ALL_TESTS();
}
