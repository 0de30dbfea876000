#include "bag_recording.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include <binloc_msgs/BinauralAudio.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

namespace binloc {
namespace {

constexpr int64_t kPosePeriodNs = 10'000'000;
static_assert(kPosePeriodNs == static_cast<int64_t>(kBagPosePeriod * 1e9 + 0.5), "pose period in ns and s");

// Every transform of /tf and /tf_static, kept for the bag's whole span.
void loadTf(const rosbag::Bag& bag, tf2::BufferCore& tf) {
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/tf", "/tf_static"}));
  for (const rosbag::MessageInstance& m : view) {
    const auto msg = m.instantiate<tf2_msgs::TFMessage>();
    if (!msg) continue;  // another type on a tf topic: not a transform
    const bool is_static = m.getTopic() == "/tf_static";
    for (const auto& transform : msg->transforms) tf.setTransform(transform, "bag", is_static);
  }
}

Pose2 planarPose(const geometry_msgs::TransformStamped& t) {
  const auto& q = t.transform.rotation;
  return {t.transform.translation.x, t.transform.translation.y,
          std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))};
}

}  // namespace

BagRecording readBagRecording(const std::string& path, const BagSelection& sel) {
  const auto fail = [&path](const std::string& what) { return std::runtime_error(path + ": " + what); };
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw fail(std::string("not a readable bag (") + e.what() + ")");
  }
  const std::string chain = "tf " + sel.world_frame + " -> " + sel.head_frame;
  try {
    rosbag::View audio_view(bag, rosbag::TopicQuery(sel.audio_topic));
    if (audio_view.size() == 0) throw fail("no message on " + sel.audio_topic + " (pick the audio topic with --audio-topic)");
    const ros::Time first = audio_view.getBeginTime();
    rosbag::View whole(bag);  // tf is kept for the whole bag: tf2 drops what is older than its cache time
    tf2::BufferCore tf(ros::Duration((whole.getEndTime() - whole.getBeginTime()).toSec() + 60.0));
    loadTf(bag, tf);

    BagRecording rec;
    rec.audio.channels = 2;
    ros::Time start;  // stamp of the first kept sample; zero until tf knows the head
    uint64_t next_index = 0;
    size_t number = 0;
    for (const rosbag::MessageInstance& m : audio_view) {
      ++number;
      const auto msg = m.instantiate<binloc_msgs::BinauralAudio>();
      std::ostringstream where;
      where << sel.audio_topic << " message " << number << " (t = " << (m.getTime() - first).toSec() << " s in the bag)";
      if (!msg) throw fail(sel.audio_topic + " is of type " + m.getDataType() + ", not binloc_msgs/BinauralAudio");
      if (msg->channel_count != 2 || msg->samples.size() % 2 != 0)
        throw fail(where.str() + ": " + std::to_string(msg->channel_count) + " channel(s), " +
                   std::to_string(msg->samples.size()) + " samples; binloc needs 2 (left, right)");
      if (number == 1) {
        if (!(msg->sample_rate > 0.0)) throw fail(where.str() + ": sample rate " + std::to_string(msg->sample_rate) + " Hz");
        rec.audio.sample_rate = msg->sample_rate;
      } else {
        if (msg->sample_rate != rec.audio.sample_rate) {
          std::ostringstream e;
          e << where.str() << ": the sample rate changes from " << rec.audio.sample_rate << " to " << msg->sample_rate
            << " Hz; replay a recording of one rate";
          throw fail(e.str());
        }
        if (msg->first_sample_index != next_index) {
          std::ostringstream e;
          e << where.str() << ": first_sample_index " << msg->first_sample_index << ", expected " << next_index
            << (msg->first_sample_index > next_index ? " (samples lost)" : " (samples repeated)")
            << "; binloc_replay needs gap-free audio";
          throw fail(e.str());
        }
      }
      next_index = msg->first_sample_index + msg->samples.size() / 2;
      if (start.isZero()) {
        if (!tf.canTransform(sel.world_frame, sel.head_frame, msg->header.stamp)) continue;
        start = msg->header.stamp;
      }
      rec.audio.samples.insert(rec.audio.samples.end(), msg->samples.begin(), msg->samples.end());
    }
    if (start.isZero()) throw fail("no " + chain + " in /tf, /tf_static during the audio (pick the frames with --world-frame, --head-frame)");

    const double duration = static_cast<double>(rec.audio.frames()) / rec.audio.sample_rate;
    for (int64_t k = 0; static_cast<double>(k) * kBagPosePeriod < duration + kBagPosePeriod; ++k) {
      const ros::Time stamp = start + ros::Duration().fromNSec(k * kPosePeriodNs);
      if (!tf.canTransform(sel.world_frame, sel.head_frame, stamp)) break;  // tf ends before the audio
      rec.trajectory.append(static_cast<double>(k) * kBagPosePeriod, planarPose(tf.lookupTransform(sel.world_frame, sel.head_frame, stamp)));
    }
    const double covered = rec.trajectory.endTime() * rec.audio.sample_rate;
    if (covered < static_cast<double>(rec.audio.frames()))
      rec.audio.samples.resize(2 * static_cast<size_t>(std::floor(covered)));
    return rec;
  } catch (const rosbag::BagException& e) {
    throw fail(std::string("unreadable bag (") + e.what() + ")");
  } catch (const tf2::TransformException& e) {
    throw fail(chain + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw fail(chain + ": " + e.what());
  }
}

}  // namespace binloc
