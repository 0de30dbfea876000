#include "binloc/component/component.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace binloc {
namespace component {

namespace {
double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

void copyName(char* dst, const char* src) { std::snprintf(dst, kNameSize, "%s", src); }
}  // namespace

Component::Component(std::unique_ptr<Pipeline> pipeline, const Attributes& attributes, const ComponentOptions& options)
    : pipeline_(std::move(pipeline)),
      strategies_(pipeline_->strategies()),
      options_(options),
      audio_in_(options.audio_slots),
      pose_in_(options.pose_slots),
      requests_(64),
      accepted_(attributes),
      attrs_(attributes),
      audio_(pipeline_->sampleRate(), pipeline_->windowFrames()),
      poses_(options.pose_history),
      window_(2 * pipeline_->windowFrames()),
      events_(16),
      executive_(options.filter_period_ns, rt::Timeline{options.clock, rt::sleepUntilNs}) {
  const std::string bad = validate(attributes, strategies_);
  if (!bad.empty()) throw std::invalid_argument(bad);
  pipeline_->selectStrategy(attrs_.strategy);
  executive_.addTask("filter", 1, [this](std::int64_t release) { filterTask(release); });
  executive_.addTask("control", options.control_multiple, [this](std::int64_t release) { controlTask(release); });
  executive_.setCycleHook([this](std::int64_t release) { cycleEnd(release); });
}

Component::~Component() { stop(); }

void Component::start(const rt::RealtimeOptions& options, std::function<void(const rt::RealtimeStatus&)> on_realtime) {
  executive_.start(options, [this, on_realtime](const rt::RealtimeStatus& status) {
    rt_fifo_ = status.fifo;
    rt_locked_ = status.memory_locked;
    if (on_realtime) on_realtime(status);
  });
}

void Component::stop() { executive_.stop(); }

// ---------------------------------------------------------------- in ports

AudioChunk* Component::beginAudio() {
  AudioChunk* slot = audio_in_.beginPush();
  if (!slot) audio_dropped_.fetch_add(1, std::memory_order_relaxed);
  return slot;
}

void Component::commitAudio() { audio_in_.commitPush(); }

bool Component::pushPose(const StampedPose& pose) { return pose_in_.tryPush(pose); }

void Component::setJoints(const JointArray& joints, bool fault, const char* detail) {
  std::lock_guard<std::mutex> lock(neck_writer_);
  NeckInput& in = neck_in_.back();
  in.joints = joints;
  in.fault = fault;
  std::snprintf(in.detail, sizeof(in.detail), "%s", detail ? detail : "");
  neck_in_.publish();
}

// ---------------------------------------------------------------- services

bool Component::queue(const Request& request) { return requests_.tryPush(request); }

std::uint32_t Component::localize(const LocalizeGoal& goal, std::string* error) {
  std::lock_guard<std::mutex> lock(producers_);
  Attributes with_goal = accepted_;
  if (goal.strategy[0] != '\0') copyName(with_goal.strategy, goal.strategy);  // it becomes the current one
  *error = validate(with_goal, strategies_);
  if (error->empty() && !std::isfinite(goal.entropy_threshold)) {
    *error = "e_bad_param: entropy_threshold must be a finite number of nats (got " +
             std::to_string(goal.entropy_threshold) + ")";
  }
  if (error->empty() && !(goal.timeout >= 0.0 && std::isfinite(goal.timeout))) {
    *error = "e_bad_param: timeout must be >= 0 s, 0 for none (got " + std::to_string(goal.timeout) + ")";
  }
  if (!error->empty()) return 0;
  Request r;
  r.kind = Request::Kind::kLocalize;
  r.instance = next_instance_++;
  r.goal = goal;
  if (!queue(r)) {
    *error = "the component's request queue is full; retry";
    return 0;
  }
  copyName(accepted_.strategy, with_goal.strategy);
  return r.instance;
}

void Component::interruptLocalize(std::uint32_t instance) {
  std::lock_guard<std::mutex> lock(producers_);
  Request r;
  r.kind = Request::Kind::kInterrupt;
  r.instance = instance;
  queue(r);
}

void Component::reset() {
  std::lock_guard<std::mutex> lock(producers_);
  Request r;
  r.kind = Request::Kind::kReset;
  queue(r);
}

std::string Component::setAttributes(const Attributes& attributes) {
  std::lock_guard<std::mutex> lock(producers_);
  const std::string bad = validate(attributes, strategies_);
  if (!bad.empty()) return bad;
  Request r;
  r.kind = Request::Kind::kAttributes;
  r.attrs = attributes;
  if (!queue(r)) return "the component's request queue is full; retry";
  accepted_ = attributes;
  return "";
}

Attributes Component::attributes() const {
  std::lock_guard<std::mutex> lock(producers_);
  return accepted_;
}

// ---------------------------------------------------------------- filter task

void Component::drainInputs() {
  while (const AudioChunk* chunk = audio_in_.front()) {
    Exception gap;
    if (!audio_.ingest(*chunk, gap)) {
      last_gap_ = gap;
      last_exception_ = gap;
    }
    newest_arrival_ns_ = chunk->arrival_ns;
    newest_chunk_period_ns_ = static_cast<std::int64_t>(chunk->frames / audio_.sampleRate() * 1e9);
    last_audio_ns_ = chunk->arrival_ns;
    audio_in_.popFront();
  }
  StampedPose pose;
  while (pose_in_.tryPop(&pose)) {
    if (std::isfinite(pose.stamp) && std::isfinite(pose.pose.x) && std::isfinite(pose.pose.y) &&
        std::isfinite(pose.pose.yaw)) {
      poses_.push(pose);
    } else {
      ++nonfinite_inputs_;  // a window needing this time raises e_no_tf beyond tf_tolerance
    }
  }
  if (neck_in_.fetch()) {
    const NeckInput& in = neck_in_.front();
    for (std::size_t i = 0; i < in.joints.count; ++i) {
      if (!std::isfinite(in.joints.position[i])) {
        ++nonfinite_inputs_;  // keep the last finite angle; the fault state is still news
        continue;
      }
      const int known = neck_.joints.find(in.joints.nameOf(i));
      if (known >= 0) {
        neck_.joints.position[known] = in.joints.position[i];
        neck_.joints.velocity[known] = in.joints.velocity[i];
      } else {
        neck_.joints.add(in.joints.nameOf(i), in.joints.position[i], in.joints.velocity[i]);  // full: ignored
      }
    }
    neck_.fault = in.fault;
    std::memcpy(neck_.detail, in.detail, sizeof(neck_.detail));
  }
}

void Component::filterTask(std::int64_t release_ns) {
  drainRequests();
  drainInputs();
  if (attrs_.phase_lock) awaitOverdueChunk(release_ns);
  if (audio_.windowReady()) runFilterStep(release_ns);
  if (attrs_.phase_lock) lockPhase(release_ns);
}

void Component::awaitOverdueChunk(std::int64_t release_ns) {
  // The grid is locked phase_margin after the chunk arrivals; a chunk later than that (the
  // driver's or the transport's jitter) would leave this step with audio one chunk old. Wait
  // for it in short sleeps, bounded by late_chunk_grace; a stream that stopped costs at most
  // the grace per step. Lateness and grace are measured on the one clock of the arrivals and
  // the releases.
  if (newest_arrival_ns_ == 0 || newest_chunk_period_ns_ <= 0) return;
  const std::int64_t give_up = release_ns + static_cast<std::int64_t>(attrs_.late_chunk_grace * 1e9);
  constexpr std::int64_t kStepNs = 100000;  // 0.1 ms
  bool waited = false;
  for (;;) {
    const std::int64_t now = options_.clock();
    if (now - newest_arrival_ns_ <= newest_chunk_period_ns_ || now >= give_up) {
      if (waited) {
        ++late_chunk_waits_;
        executive_.markComputeStart(now);
      }
      return;
    }
    rt::sleepForNs(kStepNs);
    drainInputs();
    waited = true;
  }
}

void Component::runFilterStep(std::int64_t release_ns) {
  const double t = audio_.takeWindow(window_.data());
  ++windows_;

  LikelihoodPort& lik = likelihood_.back();
  pipeline_->estimate(window_.data(), &lik);
  // Stage 1 refuses a window of bad numbers, clipping or digital silence: it then carries no direction,
  // and the filter below only predicts.
  refused_windows_.count(lik.refusal);
  lik.header.seq = windows_;
  lik.header.stamp = t;
  lik.header.audio_arrival_ns = newest_arrival_ns_;
  lik.header.release_ns = release_ns;
  likelihood_.publish();

  Pose2 head;
  head_pose_known_ = poses_.at(t, attrs_.tf_tolerance, &head);
  if (!head_pose_known_) {
    ++tf_misses_;
    last_tf_miss_.raise(ExceptionCode::kNoTf, "no odom -> head pose within %.3f s of the window at t = %.3f s",
                        attrs_.tf_tolerance, t);
    last_exception_ = last_tf_miss_;
    return;
  }
  PosteriorPort& post = posterior_.back();
  pipeline_->filter(t, head, &post);
  post.head_in_odom = head;
  filter_health_ = post.filter_health;
  if (!allFinite(post)) {
    // The last resort behind the filter's own checks: never publish it, start the filter over.
    ++posterior_rejections_;
    pipeline_->resetFilter();
    last_exception_.raise(ExceptionCode::kNonfinitePosterior,
                          "the posterior of the window at t = %.3f s was not finite: not published, filter reset "
                          "(it self-initialises from the next active window)",
                          t);
    return;
  }
  post.header.seq = ++filter_steps_;
  post.header.stamp = t;
  post.header.audio_arrival_ns = newest_arrival_ns_;
  post.header.release_ns = release_ns;
  posterior_.publish();
}

void Component::lockPhase(std::int64_t release_ns) {
  if (newest_arrival_ns_ == 0 || newest_chunk_period_ns_ <= 0) return;
  // Lateness of this release after the newest chunk, wanted at phase_margin. Either move the
  // grid earlier onto this chunk or later onto the next one, whichever is nearer; a small
  // gain and a dead band keep the transport jitter of single chunks out of the grid.
  const std::int64_t lateness = release_ns - newest_arrival_ns_;
  const std::int64_t margin = static_cast<std::int64_t>(attrs_.phase_margin * 1e9);
  const std::int64_t earlier = margin - lateness;
  const std::int64_t later = newest_chunk_period_ns_ + margin - lateness;
  const std::int64_t error = std::llabs(earlier) < std::llabs(later) ? earlier : later;
  constexpr std::int64_t kDeadBand = 250000;  // 0.25 ms
  if (std::llabs(error) > kDeadBand) executive_.shiftPhase(error / 4);
}

// ---------------------------------------------------------------- control task

void Component::drainRequests() {
  Request r;
  while (requests_.tryPop(&r)) {
    switch (r.kind) {
      case Request::Kind::kLocalize:
        // An earlier request that never started ends as interrupted by this one.
        if (localize_.pending() != 0) emitEnd(localize_.pending(), ActivityEnd::kInterrupted, Exception());
        pending_goal_ = r.goal;
        localize_.request(r.instance);
        break;
      case Request::Kind::kInterrupt:
        if (localize_.pending() != 0 && (r.instance == 0 || r.instance == localize_.pending())) {
          emitEnd(localize_.pending(), ActivityEnd::kInterrupted, Exception());
          localize_.dropPending();
        }
        if (r.instance == 0 || r.instance == localize_.instance()) localize_.interrupt();
        break;
      case Request::Kind::kReset:
        pipeline_->resetFilter();
        break;
      case Request::Kind::kAttributes:
        if (std::strcmp(r.attrs.strategy, attrs_.strategy) != 0) pipeline_->selectStrategy(r.attrs.strategy);
        attrs_ = r.attrs;
        break;
    }
  }
}

void Component::controlTask(std::int64_t release_ns) {
  control_release_ns_ = release_ns;
  drainRequests();
  const Activity::Step step = localize_.step(*this);
  if (step.ended != 0) {
    if (step.end == ActivityEnd::kFailed) last_exception_ = step.exception;
    emitEnd(step.ended, step.end, step.exception);
  }
}

void Component::emitEnd(std::uint32_t instance, ActivityEnd end, const Exception& exception) {
  ActivityEvent* e = events_.beginPush();
  if (!e) return;  // the ROS side stopped reading; it times the goal out itself
  e->instance = instance;
  e->end = end;
  e->exception = exception;
  e->estimate = posterior_.lastPublished();
  events_.commitPush();
}

CodelState Component::startCodel() {
  goal_ = pending_goal_;
  goal_start_ns_ = options_.clock();
  goal_gaps_ = audio_.gaps();
  goal_tf_misses_ = tf_misses_;
  goal_threshold_ = goal_.entropy_threshold;
  pause_.clear();
  if (goal_.strategy[0] != '\0' && std::strcmp(goal_.strategy, attrs_.strategy) != 0) {
    copyName(attrs_.strategy, goal_.strategy);
    pipeline_->selectStrategy(attrs_.strategy);
  }
  pipeline_->resetControl();
  return CodelState::kExec;
}

// The inputs' outage now (code none: nominal). A gap or a tf miss is an event: it is taken
// once, so the pause it starts ends at the next step without a new one.
Exception Component::outage(std::int64_t now_ns) {
  Exception e;
  const std::int64_t audio_ref = std::max(last_audio_ns_, goal_start_ns_);
  if (neck_.fault) {
    e.raise(ExceptionCode::kNeckFault, "neck drive fault: %s", neck_.detail);
  } else if (seconds(now_ns - audio_ref) > attrs_.no_audio_timeout) {
    e.raise(ExceptionCode::kNoAudio, "no audio chunk for %.3f s (limit %.3f s)", seconds(now_ns - audio_ref),
            attrs_.no_audio_timeout);
  } else if (audio_.gaps() != goal_gaps_) {
    e = last_gap_;
  } else if (tf_misses_ != goal_tf_misses_) {
    e = last_tf_miss_;
  }
  goal_gaps_ = audio_.gaps();
  goal_tf_misses_ = tf_misses_;
  return e;
}

CodelState Component::execCodel() {
  const std::int64_t now = options_.clock();
  const bool was_paused = pause_.paused();
  Exception e;
  const OutagePause::Verdict verdict = pause_.step(outage(now), now, attrs_.outage_grace, &e);
  if (!e && goal_.timeout > 0.0 && seconds(now - goal_start_ns_) > goal_.timeout) {  // paused or not
    e.raise(ExceptionCode::kTimeout, "entropy still above %.3f nats after the goal's %.1f s", goal_threshold_,
            goal_.timeout);
  }
  if (e) {
    localize_.fail(e);
    return CodelState::kStop;
  }
  const PosteriorPort& post = posterior_.lastPublished();
  if (goalEntropy(post) < goal_threshold_) {  // every track initialised and certain
    localize_.succeed();
    return CodelState::kStop;
  }
  if (verdict == OutagePause::Verdict::kPause) {
    // The drives hold still (fresh zero commands, not their watchdog) while the inputs are out;
    // the controller starts again from rest when they return.
    if (!was_paused) pipeline_->resetControl();
    publishZeroCommand();
    return CodelState::kExec;
  }
  CommandPort& cmd = command_.back();
  pipeline_->control(neck_.joints, &cmd);
  cmd.moving = true;
  cmd.header.seq = ++command_seq_;
  cmd.header.stamp = post.header.stamp;
  cmd.header.audio_arrival_ns = post.header.audio_arrival_ns;
  cmd.header.release_ns = control_release_ns_;
  copyName(cmd.strategy, attrs_.strategy);
  command_.publish();
  return CodelState::kExec;
}

void Component::stopCodel() {
  pipeline_->resetControl();
  publishZeroCommand();
}

void Component::publishZeroCommand() {
  CommandPort& cmd = command_.back();
  cmd.moving = false;
  cmd.base_vx = cmd.base_vy = cmd.base_wz = 0.0;
  // Zero for every joint commanded last (else every joint measured): the drives stop now
  // rather than at their watchdog.
  const JointArray& last = command_.lastPublished().joints;
  cmd.joints = last.count > 0 ? last : neck_.joints;
  cmd.joints.position.fill(0.0);
  cmd.joints.velocity.fill(0.0);
  cmd.header.seq = ++command_seq_;
  cmd.header.stamp = posterior_.lastPublished().header.stamp;
  cmd.header.audio_arrival_ns = 0;
  cmd.header.release_ns = control_release_ns_;
  copyName(cmd.strategy, attrs_.strategy);
  command_.publish();
}

// ---------------------------------------------------------------- state port

void Component::cycleEnd(std::int64_t) {
  StatePort& s = state_.back();
  const std::vector<rt::TaskStats>& stats = executive_.stats();
  s.task_count = std::min(stats.size(), s.tasks.size());
  for (std::size_t i = 0; i < s.task_count; ++i) s.tasks[i] = stats[i];
  s.header.seq = ++state_seq_;
  s.header.stamp = posterior_.lastPublished().header.stamp;
  s.codel = localize_.state();
  s.activity_instance = localize_.instance();
  s.paused_on = pause_.cause();
  s.paused_for = pause_.pausedFor(options_.clock());
  s.pauses = pause_.pauses();
  s.last_exception = last_exception_;
  s.audio_gaps = audio_.gaps();
  s.audio_dropped_chunks = audio_dropped_.load(std::memory_order_relaxed);
  s.windows = windows_;
  s.filter_steps = filter_steps_;
  s.late_chunk_waits = late_chunk_waits_;
  s.nonfinite_chunks = audio_.nonFiniteChunks();
  s.nonfinite_samples = audio_.nonFiniteSamples();
  s.nonfinite_windows = refused_windows_.nonfinite;
  s.silent_windows = refused_windows_.silent;
  s.clipped_chunks = audio_.clippedChunks();
  s.clipped_samples = audio_.clippedSamples();
  s.clipped_windows = refused_windows_.clipped;
  s.nonfinite_inputs = nonfinite_inputs_;
  s.posterior_rejections = posterior_rejections_;
  s.filter = filter_health_;
  s.audio_age = last_audio_ns_ == 0 ? -1.0 : seconds(options_.clock() - last_audio_ns_);
  s.head_pose_known = head_pose_known_;
  s.neck_fault = neck_.fault;
  s.fifo = rt_fifo_.load(std::memory_order_relaxed);
  s.memory_locked = rt_locked_.load(std::memory_order_relaxed);
  copyName(s.strategy, attrs_.strategy);
  state_.publish();
  cycle_done_.post();
}

// Several cycles may have ended since the last wait: one wake-up serves them all.
bool Component::waitForCycle(std::int64_t timeout_ns) { return cycle_done_.waitFor(timeout_ns); }

}  // namespace component
}  // namespace binloc
