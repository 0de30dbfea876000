#pragma once
// The out ports of the component, as fixed-capacity values: the periodic path writes them into
// preallocated LatestValue buffers and the ROS side turns them into messages on its own thread.
// Every port carries `seq` (increments per write) and `audio_arrival_ns`, the CLOCK_MONOTONIC
// arrival of the newest audio the value depends on, for end-to-end latency accounts.
#include <array>
#include <cstddef>
#include <cstdint>

#include "binloc/common/joints.h"
#include "binloc/common/pose2.h"
#include "binloc/component/exception.h"
#include "binloc/filter/filter_health.h"
#include "binloc/pipeline/window_refusal.h"
#include "binloc/rt/task_stats.h"

namespace binloc {
namespace component {

constexpr std::size_t kMaxAzimuths = 1441;  // 0.25 deg grid
constexpr std::size_t kMaxPeaks = 8;
constexpr std::size_t kMaxHypotheses = 128;
constexpr std::size_t kNameSize = 32;

struct PortHeader {
  std::uint64_t seq = 0;
  double stamp = 0.0;  // s, on the audio stamps' clock (ROS time)
  std::int64_t audio_arrival_ns = 0;
  std::int64_t release_ns = 0;  // CLOCK_MONOTONIC release of the task run that wrote it
};

/// Stage 1 output for one window (binloc_msgs/AzimuthLikelihood).
struct LikelihoodPort {
  PortHeader header;
  std::size_t count = 0;
  std::array<double, kMaxAzimuths> azimuth{}, log_likelihood{};
  double best_azimuth = 0.0;
  std::size_t peak_count = 0;
  std::array<double, kMaxPeaks> peak_azimuth{}, peak_log_likelihood{};
  bool valid = false;  // stage 1 analysed the window (false: non-finite samples or digital silence)
  WindowRefusal refusal = WindowRefusal::kNone;  // why it did not
  bool active = false;
  double statistic = 0.0, threshold = 0.0, noise_variance = 0.0;
};

struct HypothesisValue {
  double weight = 0.0;
  double mean[2] = {0.0, 0.0};
  double cov[4] = {0.0, 0.0, 0.0, 0.0};  // row-major
};

constexpr std::size_t kMaxTracks = 4;
/// The id of the one track the filter makes until several sources are tracked (issue 16). Ids
/// start at 1, so that 0 never names a track; a filter reset starts this track over under the
/// same id (the bag migration rule gives the old single-source posteriors this id too).
constexpr std::uint32_t kSingleTrackId = 1;

/// One tracked source (binloc_msgs/Track): the posterior mixture over its position in the head
/// frame and what the moment-matched Gaussian says.
struct TrackValue {
  std::uint32_t id = 0;  // stable over the track's life
  bool initialised = false;
  std::size_t count = 0;
  std::array<HypothesisValue, kMaxHypotheses> hypotheses{};  // heaviest first
  double mean[2] = {0.0, 0.0};
  double cov[4] = {0.0, 0.0, 0.0, 0.0};
  double entropy = 0.0, azimuth = 0.0, range = 0.0;
  std::size_t most_probable = 0;
  bool front_back_resolved = false;
};

/// Stage 2 output for one filter step (binloc_msgs/Posterior): the tracks, with the head pose
/// they refer to.
struct PosteriorPort {
  PortHeader header;
  Pose2 head_in_odom;          // head pose at the window time
  FilterHealth filter_health;  // the filter's numerical faults so far (not part of the message)
  std::size_t track_count = 0;
  std::array<TrackValue, kMaxTracks> tracks{};
};

/// Whether every number of `port` that is published (each track's hypotheses, moment-matched
/// mean and covariance, entropy, azimuth, range; the head pose) is finite.
bool allFinite(const PosteriorPort& port);

/// The Localize goal's measure of `port`: the largest entropy of its tracks (nats), +inf when it
/// has no track or a track is not initialised. A goal succeeds when every track is certain,
/// i.e. when this falls below its threshold.
double goalEntropy(const PosteriorPort& port);

/// Stage 3 output (the base twist for /cmd_vel and the joints' velocities for neck/command).
struct CommandPort {
  PortHeader header;
  bool moving = false;  // false: the zero command that stops the motion
  double base_vx = 0.0, base_vy = 0.0, base_wz = 0.0;
  JointArray joints;  // velocity per joint of the head, rad/s (position unused)
  char strategy[kNameSize] = {0};
};

enum class CodelState : unsigned char { kEther, kStart, kExec, kStop };
const char* codelStateName(CodelState state);

/// The component-state port (in the manner of genom_state): task accounts, the activity and its
/// codel, the input health.
struct StatePort {
  PortHeader header;
  std::array<rt::TaskStats, 2> tasks{};
  std::size_t task_count = 0;
  char activity[kNameSize] = "Localize";
  CodelState codel = CodelState::kEther;
  std::uint32_t activity_instance = 0;  // goal sequence number of the running instance (0: none)
  Exception paused_on;                  // the outage the running instance is paused on (none: running)
  double paused_for = 0.0;              // s the pause has lasted
  std::uint64_t pauses = 0;             // Localize pauses on outages (outage_grace) since the start
  Exception last_exception;             // the last exception raised by any service
  std::uint64_t audio_gaps = 0, audio_dropped_chunks = 0, windows = 0, filter_steps = 0;
  std::uint64_t late_chunk_waits = 0;  // filter runs that waited (bounded) for an overdue chunk
  // Bad numbers, each detected, counted and skipped (issue 11):
  std::uint64_t nonfinite_chunks = 0, nonfinite_samples = 0;  // audio chunks holding NaN/Inf samples
  std::uint64_t nonfinite_windows = 0;                        // windows stage 1 refused: they held non-finite samples
  std::uint64_t silent_windows = 0;  // windows stage 1 refused: digital silence, or nothing in its band
  std::uint64_t clipped_chunks = 0, clipped_samples = 0;  // audio chunks holding clipped samples (clipping.h)
  std::uint64_t clipped_windows = 0;       // windows stage 1 refused: more than max_clipped_fraction clipped
  std::uint64_t nonfinite_inputs = 0;      // head poses or joint positions that were not finite: ignored
  std::uint64_t posterior_rejections = 0;  // non-finite posteriors: not published, filter reset
  FilterHealth filter;                     // the filter's own numerical faults
  double audio_age = 0.0;                  // s since the newest chunk arrived (-1: none yet)
  bool head_pose_known = false;
  bool neck_fault = false;
  bool fifo = false, memory_locked = false;
  char strategy[kNameSize] = {0};
};

}  // namespace component
}  // namespace binloc
