#pragma once
// The binloc component (GenoM3 style, ROS-free): two periodic tasks on one real-time thread,
//   filter  (20 Hz): takes the audio and head poses handed in by the ROS callbacks, runs stage 1
//                    on the newest window, hands stage 2 the head pose at the window's time
//                    (the chain of stages predicts and updates); writes the likelihood and
//                    posterior ports;
//   control (10 Hz): runs the Localize activity's codels; its exec codel runs stage 3 and
//                    writes the command port;
// services (called from any non-real-time thread; bounded, lock-free hand-off to the tasks):
//   Localize (activity), Stop and Reset (functions), the attributes (validated first);
// and named exceptions (exception.h) that end a Localize instance.
// Bad numbers (NaN/Inf audio, silent windows, non-finite poses, a filter fault) are detected,
// counted in the state port and skipped; a non-finite posterior is never published.
// Nothing in the periodic path allocates or blocks once the first windows have run: the audio
// slots, pose samples, ports and the pipeline's storage are all allocated up front.
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "binloc/component/activity.h"
#include "binloc/component/attributes.h"
#include "binloc/component/audio_input.h"
#include "binloc/component/exception.h"
#include "binloc/component/outage_pause.h"
#include "binloc/component/pipeline.h"
#include "binloc/component/pose_history.h"
#include "binloc/component/ports.h"
#include "binloc/rt/latest_value.h"
#include "binloc/rt/periodic_executive.h"
#include "binloc/rt/spsc_ring.h"
#include "binloc/rt/wakeup.h"

namespace binloc {
namespace component {

struct LocalizeGoal {
  char strategy[kNameSize] = {0};  // empty: keep the current strategy
  double entropy_threshold = 0.0;  // nats (a differential entropy: any finite value); success: goalEntropy() below it
  double timeout = 0.0;            // s, 0: none
};

/// A Localize instance that ended, as the ROS side reports it (action result).
struct ActivityEvent {
  std::uint32_t instance = 0;
  ActivityEnd end = ActivityEnd::kNone;
  Exception exception;
  PosteriorPort estimate;  // the newest posterior when it ended, every track
};

struct ComponentOptions {
  std::int64_t filter_period_ns = 50000000;  // 20 Hz
  int control_multiple = 2;                  // control every 2 filter periods: 10 Hz
  std::size_t audio_slots = 64;              // chunks in flight (0.64 s of 10 ms chunks)
  std::size_t pose_slots = 512;
  std::size_t pose_history = 512;
  /// CLOCK_MONOTONIC ns of the audio arrivals, the exceptions' time-outs, the wait for a late
  /// chunk and the tasks' accounts. Tests that step the tasks themselves pass a scripted clock;
  /// the thread of start() sleeps on CLOCK_MONOTONIC, so it needs this one.
  std::int64_t (*clock)() = rt::monotonicNowNs;
  /// s: the control task's period (filter_period_ns x control_multiple).
  double controlPeriod() const;
  /// "" when the options are consistent and `controller_period` (the controller's
  /// `controller.period`, s) is the control task's period; else a line naming the parameter,
  /// both values and the remedy.
  std::string validate(double controller_period) const;
};

/// What the reader of an out port may do: take the newest value and look at it (the writer's
/// side, back() and publish(), belongs to the tasks).
template <class T>
class PortReader {
 public:
  explicit PortReader(rt::LatestValue<T>& port) : port_(port) {}
  /// Takes the newest value if one was published since; whether front() changed.
  bool fetch() { return port_.fetch(); }
  /// The value taken by the last successful fetch().
  const T& front() const { return port_.front(); }

 private:
  rt::LatestValue<T>& port_;
};

class Component : private ActivityCodels {
 public:
  Component(std::unique_ptr<Pipeline> pipeline, const Attributes& attributes,
            const ComponentOptions& options = ComponentOptions());
  ~Component() override;

  // ---- real-time thread ----
  void start(const rt::RealtimeOptions& options, std::function<void(const rt::RealtimeStatus&)> on_realtime);
  void stop();

  // ---- in ports (one producer thread each: the audio callback) ----
  /// A free audio slot to fill, or nullptr when all are in flight (the chunk is dropped,
  /// counted, and shows up downstream as e_audio_gap).
  AudioChunk* beginAudio();
  void commitAudio();
  /// Head pose in odom at a time (from tf). False when the hand-off is full.
  bool pushPose(const StampedPose& pose);
  /// The head's joint state (positions by name) and the drive fault (from the neck driver); any
  /// thread, latest value wins. Non-finite positions are counted and their joints keep their
  /// last finite position.
  void setJoints(const JointArray& joints, bool fault, const char* detail);

  // ---- services (any non-real-time thread) ----
  /// Validates and queues a Localize request; returns its instance id (> 0), or 0 with `error`
  /// (an e_bad_param line) when refused.
  std::uint32_t localize(const LocalizeGoal& goal, std::string* error);
  /// Interrupts the running Localize (function Stop, or a cancel of that instance).
  void interruptLocalize(std::uint32_t instance = 0);
  void reset();
  /// Validates and queues new attributes; "" when accepted, else the reason.
  std::string setAttributes(const Attributes& attributes);
  Attributes attributes() const;
  std::vector<std::string> strategies() const { return strategies_; }

  // ---- out ports (one reader thread: the ROS publisher) ----
  /// Waits until the tasks have written the ports (a cycle ended) or `timeout_ns` of
  /// CLOCK_MONOTONIC passed.
  bool waitForCycle(std::int64_t timeout_ns);
  PortReader<LikelihoodPort> likelihoodPort() { return PortReader<LikelihoodPort>(likelihood_); }
  PortReader<PosteriorPort> posteriorPort() { return PortReader<PosteriorPort>(posterior_); }
  PortReader<CommandPort> commandPort() { return PortReader<CommandPort>(command_); }
  PortReader<StatePort> statePort() { return PortReader<StatePort>(state_); }
  bool nextEvent(ActivityEvent* event) { return events_.tryPop(event); }

  // ---- task bodies, public so that tests step the component without the thread ----
  void filterTask(std::int64_t release_ns);
  void controlTask(std::int64_t release_ns);
  void cycleEnd(std::int64_t release_ns);
  rt::PeriodicExecutive& executive() { return executive_; }

 private:
  struct Request {
    enum class Kind : unsigned char { kLocalize, kInterrupt, kReset, kAttributes } kind = Kind::kLocalize;
    std::uint32_t instance = 0;
    LocalizeGoal goal;
    Attributes attrs;
  };
  struct NeckInput {
    JointArray joints;
    bool fault = false;
    char detail[Exception::kDetailSize] = {0};
  };

  bool queue(const Request& request);
  void drainRequests();
  void drainInputs();
  void runFilterStep(std::int64_t now_ns);
  void lockPhase(std::int64_t release_ns);
  void awaitOverdueChunk(std::int64_t release_ns);
  void emitEnd(std::uint32_t instance, ActivityEnd end, const Exception& exception);
  Exception outage(std::int64_t now_ns);
  void publishZeroCommand();

  CodelState startCodel() override;
  CodelState execCodel() override;
  void stopCodel() override;

  std::unique_ptr<Pipeline> pipeline_;
  const std::vector<std::string> strategies_;
  const ComponentOptions options_;

  // hand-offs from the non-real-time side
  rt::SpscRing<AudioChunk> audio_in_;
  rt::SpscRing<StampedPose> pose_in_;
  rt::SpscRing<Request> requests_;
  mutable std::mutex producers_;  // serialises the service callers (never taken by the tasks)
  std::uint32_t next_instance_ = 1;
  Attributes accepted_;  // last accepted attributes, guarded by producers_
  rt::LatestValue<NeckInput> neck_in_;
  std::mutex neck_writer_;
  std::atomic<std::uint64_t> audio_dropped_{0};

  // task-thread state
  Attributes attrs_;
  AudioAccumulator audio_;
  PoseHistory poses_;
  std::vector<float> window_;
  std::int64_t newest_arrival_ns_ = 0, newest_chunk_period_ns_ = 0;
  std::int64_t last_audio_ns_ = 0;
  std::uint64_t windows_ = 0, filter_steps_ = 0, tf_misses_ = 0, late_chunk_waits_ = 0;
  std::uint64_t nonfinite_inputs_ = 0, posterior_rejections_ = 0;
  RefusedWindows refused_windows_;
  FilterHealth filter_health_;
  Exception last_gap_, last_tf_miss_, last_exception_;
  bool head_pose_known_ = false;
  NeckInput neck_;
  std::int64_t control_release_ns_ = 0;

  // the Localize activity
  Activity localize_;
  LocalizeGoal goal_, pending_goal_;
  std::int64_t goal_start_ns_ = 0;
  std::uint64_t goal_gaps_ = 0, goal_tf_misses_ = 0;
  OutagePause pause_;
  double goal_threshold_ = 0.0;
  std::uint64_t command_seq_ = 0, state_seq_ = 0;

  // out ports
  rt::LatestValue<LikelihoodPort> likelihood_;
  rt::LatestValue<PosteriorPort> posterior_;
  rt::LatestValue<CommandPort> command_;
  rt::LatestValue<StatePort> state_;
  rt::SpscRing<ActivityEvent> events_;
  std::atomic<bool> rt_fifo_{false}, rt_locked_{false};
  rt::Wakeup cycle_done_;

  rt::PeriodicExecutive executive_;
};

}  // namespace component
}  // namespace binloc
