#include "bag_recording.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <binloc_msgs/BinauralAudio.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2/utils.h>
#include <tf2_msgs/TFMessage.h>

namespace binloc {
namespace {

constexpr int64_t kPosePeriodNs = 10'000'000;
static_assert(kPosePeriodNs == static_cast<int64_t>(kBagPosePeriod * 1e9 + 0.5), "pose period in ns and s");

// The stamps of each frame's transform on /tf (by child frame), and every frame's parent.
struct TfLinks {
  std::map<std::string, std::vector<ros::Time>> stamps;
  std::map<std::string, std::string> parent;
};

// The links (child frames) of tf's path between `a` and `b` that came from /tf.
std::vector<std::string> movingLinks(const TfLinks& links, const std::string& a, const std::string& b) {
  const auto ancestors = [&](std::string f) {
    std::vector<std::string> path{f};
    for (auto p = links.parent.find(f); p != links.parent.end() && path.size() < 1000; p = links.parent.find(f))
      path.push_back(f = p->second);
    return path;
  };
  const std::vector<std::string> up_a = ancestors(a), up_b = ancestors(b);
  std::vector<std::string> moving;
  for (const auto* path : {&up_a, &up_b})
    for (const std::string& f : *path) {
      const auto& other = path == &up_a ? up_b : up_a;
      if (std::find(other.begin(), other.end(), f) != other.end()) break;  // the common ancestor
      if (links.stamps.count(f)) moving.push_back(f);
    }
  return moving;
}

// The longest time in [from, to] without a transform of `stamps` (sorted), and where it starts.
double longestGap(const std::vector<ros::Time>& stamps, const ros::Time& from, const ros::Time& to,
                  ros::Time& gap_start) {
  double longest = 0.0;
  ros::Time previous = from;
  for (const ros::Time& t : stamps) {
    if (t <= from) continue;
    const ros::Time until = std::min(t, to);
    if ((until - previous).toSec() > longest) {
      longest = (until - previous).toSec();
      gap_start = previous;
    }
    if (t >= to) return longest;
    previous = t;
  }
  if ((to - previous).toSec() > longest) {
    longest = (to - previous).toSec();
    gap_start = previous;
  }
  return longest;
}

Pose2 planarPose(const geometry_msgs::TransformStamped& t) {
  return {t.transform.translation.x, t.transform.translation.y, tf2::getYaw(t.transform.rotation)};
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
    // One pass (a compressed bag's chunks are decompressed once): every transform into tf2, kept
    // for the whole bag (it drops what is older than its cache time), and the audio checked and
    // appended; the start is chosen once tf is complete.
    rosbag::View whole(bag);
    tf2::BufferCore tf(ros::Duration((whole.getEndTime() - whole.getBeginTime()).toSec() + 60.0));
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{sel.audio_topic, "/tf", "/tf_static"}));
    BagRecording rec;
    rec.audio.channels = 2;
    std::vector<std::pair<ros::Time, size_t>> chunks;  // each message's stamp and first value in rec.audio.samples
    TfLinks links;
    uint64_t next_index = 0;
    ros::Time first;
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() != sel.audio_topic) {
        const auto msg = m.instantiate<tf2_msgs::TFMessage>();
        if (!msg) continue;  // another type on a tf topic: not a transform
        const bool is_static = m.getTopic() == "/tf_static";
        for (const auto& transform : msg->transforms) {
          tf.setTransform(transform, "bag", is_static);
          links.parent[transform.child_frame_id] = transform.header.frame_id;
          if (!is_static) links.stamps[transform.child_frame_id].push_back(transform.header.stamp);
        }
        continue;
      }
      if (chunks.empty()) first = m.getTime();
      const auto where = [&] {
        std::ostringstream w;
        w << sel.audio_topic << " message " << chunks.size() + 1 << " (t = " << (m.getTime() - first).toSec()
          << " s in the bag)";
        return w.str();
      };
      const auto msg = m.instantiate<binloc_msgs::BinauralAudio>();
      if (!msg) throw fail(sel.audio_topic + " is of type " + m.getDataType() + ", not binloc_msgs/BinauralAudio");
      if (msg->channel_count != 2 || msg->samples.size() % 2 != 0)
        throw fail(where() + ": " + std::to_string(msg->channel_count) + " channel(s), " +
                   std::to_string(msg->samples.size()) + " samples; binloc needs 2 (left, right)");
      if (chunks.empty()) {
        if (!(msg->sample_rate > 0.0))
          throw fail(where() + ": sample rate " + std::to_string(msg->sample_rate) + " Hz");
        rec.audio.sample_rate = msg->sample_rate;
      } else {
        if (msg->sample_rate != rec.audio.sample_rate) {
          std::ostringstream e;
          e << where() << ": the sample rate changes from " << rec.audio.sample_rate << " to " << msg->sample_rate
            << " Hz; replay a recording of one rate";
          throw fail(e.str());
        }
        if (msg->first_sample_index != next_index) {
          std::ostringstream e;
          e << where() << ": first_sample_index " << msg->first_sample_index << ", expected " << next_index
            << (msg->first_sample_index > next_index ? " (samples lost)" : " (samples repeated)")
            << "; binloc_replay needs gap-free audio";
          throw fail(e.str());
        }
      }
      next_index = msg->first_sample_index + msg->samples.size() / 2;
      chunks.emplace_back(msg->header.stamp, rec.audio.samples.size());
      rec.audio.samples.insert(rec.audio.samples.end(), msg->samples.begin(), msg->samples.end());
    }
    if (chunks.empty()) throw fail("no message on " + sel.audio_topic + " (pick the audio topic with --audio-topic)");
    const auto kept = std::find_if(chunks.begin(), chunks.end(), [&](const std::pair<ros::Time, size_t>& c) {
      return tf.canTransform(sel.world_frame, sel.head_frame, c.first);
    });
    if (kept == chunks.end())
      throw fail("no " + chain +
                 " in /tf, /tf_static during the audio (pick the frames with --world-frame, --head-frame)");
    const ros::Time start = kept->first;  // t = 0
    rec.audio.samples.erase(rec.audio.samples.begin(),
                            rec.audio.samples.begin() + static_cast<std::ptrdiff_t>(kept->second));

    const double duration = static_cast<double>(rec.audio.frames()) / rec.audio.sample_rate;
    for (int64_t k = 0; static_cast<double>(k) * kBagPosePeriod < duration + kBagPosePeriod; ++k) {
      const ros::Time stamp = start + ros::Duration().fromNSec(k * kPosePeriodNs);
      if (!tf.canTransform(sel.world_frame, sel.head_frame, stamp)) break;  // tf ends before the audio
      rec.trajectory.append(static_cast<double>(k) * kBagPosePeriod,
                            planarPose(tf.lookupTransform(sel.world_frame, sel.head_frame, stamp)));
    }
    const double covered = rec.trajectory.endTime() * rec.audio.sample_rate;
    if (covered < static_cast<double>(rec.audio.frames()))
      rec.audio.samples.resize(2 * static_cast<size_t>(std::floor(covered)));

    // tf2 interpolates across any gap: a stalled transform would pass for a smooth motion.
    const ros::Time end = start + ros::Duration(rec.trajectory.endTime());
    for (const std::string& child : movingLinks(links, sel.world_frame, sel.head_frame)) {
      std::vector<ros::Time>& stamps = links.stamps[child];
      std::sort(stamps.begin(), stamps.end());
      ros::Time gap_start;
      const double gap = longestGap(stamps, start, end, gap_start);
      if (gap > sel.max_tf_gap) {
        std::ostringstream e;
        e << chain << ": no transform " << links.parent[child] << " -> " << child << " for " << gap
          << " s after t = " << (gap_start - start).toSec()
          << " s (the head pose would be interpolated across it; --max-tf-gap " << sel.max_tf_gap << " s)";
        throw fail(e.str());
      }
    }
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
