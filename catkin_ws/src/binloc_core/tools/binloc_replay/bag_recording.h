#pragma once
// binloc_replay --bag: a recorded bag as the same two inputs the WAV route reads from files,
// the ear signals and the head's trajectory in the world (design.md section 6). ROS-dependent
// translation (rosbag, tf2) kept next to the tool, out of the ROS-free library.
//
// Time origin: t = 0 is the first sample of the first audio message at whose stamp (the capture
// time of its first sample) tf knows the head in the world; the audio before it (the start-up,
// before the neck driver publishes its transform) has no pose and is left out. The head pose is
// looked up in tf (/tf + /tf_static) every 10 ms from t = 0 to one step past the audio's end;
// the samples stop where tf ends, and the audio after the last pose is left out too.
#include <string>

#include "binloc/io/wav.h"
#include "binloc/replay/trajectory.h"

namespace binloc {

struct BagSelection {
  std::string audio_topic = "/binloc/audio";  ///< binloc_msgs/BinauralAudio, 2 channels
  std::string world_frame = "odom";           ///< the trajectory's frame
  std::string head_frame = "head";            ///< the microphones' frame
  /// s: the longest time a moving link of the tf chain may go without a transform during the
  /// audio (the component's tf_tolerance); beyond it the head pose is unknown, not interpolated.
  double max_tf_gap = 0.25;
};

struct BagRecording {
  AudioBuffer audio;      ///< interleaved stereo, at the messages' sample rate
  Trajectory trajectory;  ///< head in world_frame, t from the first kept sample
};

/// The period at which the head pose is sampled from tf.
constexpr double kBagPosePeriod = 0.01;

/// Reads the bag. Throws std::runtime_error "PATH: ..." (one line) when the file is not a
/// readable bag, has no message on the audio topic, a message is not 2-channel, the sample rate
/// changes, first_sample_index skips or repeats samples, tf never gives the head in the world
/// during the audio, or a link of that chain on /tf has a gap longer than max_tf_gap in it.
BagRecording readBagRecording(const std::string& path, const BagSelection& selection);

}  // namespace binloc
