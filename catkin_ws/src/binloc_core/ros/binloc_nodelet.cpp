#include "binloc_nodelet.h"

#include <binloc_lcm/neck_state_t.hpp>
#include <binloc_msgs/NeckCommand.h>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <tf2/utils.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <pluginlib/class_list_macros.hpp>
#include <sstream>

#include "binloc/component/maths_pipeline.h"
#include "binloc/io/pipeline_params.h"
#include "namespace_claim.h"

namespace binloc_core {

using namespace binloc::component;
using binloc::rt::applyRealtime;
using binloc::rt::monotonicNowNs;
using binloc::rt::RealtimeOptions;
using binloc::rt::RealtimeStatus;
using binloc::rt::TaskStats;

namespace {
const char* kPosteriorChannel = "BINLOC_POSTERIOR";
const char* kCommandChannel = "BINLOC_MOTION_COMMAND";
const char* kNeckChannel = "BINLOC_NECK_STATE";

// The component's diagnostics policy (diagnostics.h) into diagnostic_updater.
static_assert(static_cast<int>(Level::kOk) == diagnostic_msgs::DiagnosticStatus::OK &&
                  static_cast<int>(Level::kWarn) == diagnostic_msgs::DiagnosticStatus::WARN &&
                  static_cast<int>(Level::kError) == diagnostic_msgs::DiagnosticStatus::ERROR &&
                  static_cast<int>(Level::kStale) == diagnostic_msgs::DiagnosticStatus::STALE,
              "Level follows diagnostic_msgs' levels");
void copyStatus(const Status& from, diagnostic_updater::DiagnosticStatusWrapper& to) {
  to.summary(static_cast<unsigned char>(from.level), from.message);
  for (const auto& kv : from.values) to.add(kv.first, kv.second);
}
}  // namespace

BinlocNodelet::~BinlocNodelet() {
  writers_timer_.stop();
  running_ = false;
  if (publisher_.joinable()) publisher_.join();
  if (component_) component_->stop();
  if (claimed_) releaseNamespace(getNodeHandle(), getName());
}

void BinlocNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();

  // ---- attributes and maths parameters; any refusal is fatal for this nodelet, never a crash
  MathsConfig maths;
  // The parameter file of binloc_replay's --params (likelihood, filter, controller sections), so
  // that the robot runs with the values tuned offline; empty: the library's defaults.
  std::string params_file;
  pnh.param("params", params_file, std::string());
  if (!params_file.empty()) {
    try {
      const binloc::PipelineParams file = binloc::pipelineParamsFromYaml(params_file);
      maths.likelihood = file.likelihood;
      maths.filter = file.filter;
      maths.control = file.controller;
      const std::string bad = ComponentOptions().validate(maths.control.period);  // the default task periods
      if (!bad.empty()) throw std::invalid_argument(params_file + ": " + bad);
    } catch (const std::exception& e) {
      NODELET_FATAL("binloc: not started: ~params: %s", e.what());
      return;
    }
  }
  pnh.param("hrtf", maths.hrtf_path, maths.hrtf_path);
  pnh.param("grid_step_deg", maths.grid_step_deg, maths.grid_step_deg);
  pnh.param("sample_rate", maths.sample_rate, maths.sample_rate);
  Attributes attributes;
  std::string strategy = params_file.empty() ? attributes.strategy : maths.control.strategy, error;
  pnh.param("strategy", strategy, strategy);
  for (const binloc::Param<Attributes>& p : Attributes::table().params()) {  // validated by the component
    // roscpp's param() would keep the default without a word for a value of the wrong type.
    XmlRpc::XmlRpcValue value;
    if (!pnh.getParam(p.name, value)) continue;
    const bool boolean = p.kind == binloc::ParamKind::kBoolean;
    if (boolean && value.getType() == XmlRpc::XmlRpcValue::TypeBoolean) {
      p.set(attributes, static_cast<bool>(value) ? 1.0 : 0.0);
    } else if (!boolean && value.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      p.set(attributes, static_cast<double>(value));
    } else if (!boolean && value.getType() == XmlRpc::XmlRpcValue::TypeInt) {
      p.set(attributes, static_cast<int>(value));
    } else {
      std::ostringstream got;
      got << value;
      NODELET_FATAL(
          "binloc: not started: ~%s must be %s (got %s); fix its value in the launch file or the "
          "parameter server",
          p.name.c_str(), binloc::paramKindName(p.kind), got.str().c_str());
      return;
    }
  }
  pnh.param("odom_frame", frames_.odom, frames_.odom);
  pnh.param("head_frame", frames_.head, frames_.head);
  pnh.param("source_frame", frames_.source, frames_.source);
  for (const binloc::JointSpec& j : maths.control.joints) joint_names_.push_back(j.name);
  pnh.param("neck_diagnostic", neck_diagnostic_, std::string("neck"));
  RealtimeOptions rt;
  pnh.param("fifo_priority", rt.fifo_priority, rt.fifo_priority);
  pnh.param("lock_memory", rt.lock_memory, rt.lock_memory);
  pnh.param("cpu", rt.cpu, rt.cpu);
  std::string timing_log, lcm_url;
  pnh.param("timing_log", timing_log, std::string());
  // ttl=0 unless asked otherwise: LCM's multicast stays on this host (no authentication on it).
  const char* lcm_env = std::getenv("LCM_DEFAULT_URL");
  pnh.param("lcm_url", lcm_url, std::string(lcm_env && *lcm_env ? lcm_env : "udpm://239.255.76.67:7667?ttl=0"));
  bool lcm_mirror = true;
  pnh.param("lcm", lcm_mirror, true);

  const std::string claim_error = claimNamespace(nh, getName());
  if (!claim_error.empty()) {
    NODELET_FATAL("binloc: not started: %s", claim_error.c_str());
    return;
  }
  claimed_ = true;
  try {
    if (!setStrategyName(attributes, strategy, &error)) throw std::invalid_argument(error);
    maths.control.strategy = attributes.strategy;
    component_ = std::make_unique<Component>(std::make_unique<MathsPipeline>(maths), attributes);
  } catch (const std::exception& e) {
    NODELET_FATAL("binloc: not started: %s", e.what());
    return;
  }
  sample_rate_ = maths.sample_rate;

  // ---- in ports
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
  tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  audio_sub_ = nh.subscribe("audio", 50, &BinlocNodelet::audioCallback, this, ros::TransportHints().tcpNoDelay());
  joint_sub_ = nh.subscribe("joint_states", 10, &BinlocNodelet::jointStateCallback, this);
  diagnostics_sub_ = nh.subscribe("/diagnostics", 10, &BinlocNodelet::diagnosticsCallback, this);

  // ---- out ports
  likelihood_pub_ = nh.advertise<binloc_msgs::AzimuthLikelihood>("likelihood", 10);
  posterior_pub_ = nh.advertise<binloc_msgs::Posterior>("posterior", 10);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("markers", 2);
  source_pub_ = nh.advertise<geometry_msgs::PointStamped>("source", 10);
  neck_pub_ = nh.advertise<binloc_msgs::NeckCommand>("neck/command", 10);
  cmd_vel_pub_ = nh.advertise<geometry_msgs::Twist>("/cmd_vel", 10);
  state_pub_ = nh.advertise<binloc_msgs::ComponentState>("state", 10);
  if (lcm_mirror) {
    lcm_ = std::make_unique<lcm::LCM>(lcm_url);
    if (!lcm_->good()) {
      NODELET_WARN("binloc: LCM mirror off: cannot open LCM at '%s' (LCM_DEFAULT_URL or the lcm_url parameter)",
                   lcm_url.c_str());
      lcm_.reset();
    }
  }
  if (!timing_log.empty()) {
    const std::string error = timing_.openLog(timing_log);
    if (!error.empty()) NODELET_WARN("binloc: %s; going on without it (check the timing_log parameter)", error.c_str());
  }

  // ---- services
  stop_srv_ = nh.advertiseService("stop", &BinlocNodelet::stopService, this);
  reset_srv_ = nh.advertiseService("reset", &BinlocNodelet::resetService, this);
  strategy_srv_ = nh.advertiseService("set_strategy", &BinlocNodelet::setStrategyService, this);
  param_srv_ = nh.advertiseService("set_param", &BinlocNodelet::setParamService, this);
  server_ = std::make_unique<Server>(
      nh, "localize", [this](Server::GoalHandle g) { goalCallback(g); },
      [this](Server::GoalHandle g) { cancelCallback(g); }, false);
  server_->start();

  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
  diagnostics_->setHardwareID("binloc");
  using Wrapper = diagnostic_updater::DiagnosticStatusWrapper;
  diagnostics_->add("binloc: filter task", [this](Wrapper& s) { copyStatus(taskStatus(last_state_, 0), s); });
  diagnostics_->add("binloc: control task", [this](Wrapper& s) { copyStatus(taskStatus(last_state_, 1), s); });
  diagnostics_->add("binloc: inputs", [this](Wrapper& s) { copyStatus(inputStatus(last_state_), s); });
  diagnostics_->add("binloc: latency", this, &BinlocNodelet::diagnoseLatency);
  diagnostics_->add("binloc: bad numbers", [this](Wrapper& s) { copyStatus(bad_numbers_.report(last_state_), s); });
  diagnostics_->add("binloc: command writers", [this](Wrapper& s) {
    std::lock_guard<std::mutex> lock(writers_mutex_);
    if (other_writers_.empty()) {
      s.summary(diagnostic_msgs::DiagnosticStatus::OK, "no other writer of the command topics during a goal");
    } else {
      s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, other_writers_);
    }
  });
  writers_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &BinlocNodelet::checkCommandWriters, this);

  // ---- tasks
  running_ = true;
  // The publisher turns ports into messages right after each cycle: it runs just below the
  // tasks (SCHED_FIFO when permitted) on their CPU, so a loaded system delays it no more
  // than the tasks themselves.
  RealtimeOptions publisher_rt = rt;
  publisher_rt.fifo_priority = rt.fifo_priority > 1 ? rt.fifo_priority - 1 : 0;
  publisher_rt.lock_memory = false;
  publisher_ = std::thread([this, publisher_rt] {
    const RealtimeStatus status = applyRealtime(publisher_rt);
    if (!status.warnings.empty()) NODELET_WARN("binloc: publisher thread: %s", status.warnings.c_str());
    publisherLoop();
  });
  component_->start(rt, [this](const RealtimeStatus& status) {
    // On the task thread, once, before the first cycle: the warnings are not in the periodic path.
    if (!status.warnings.empty())
      NODELET_WARN("binloc: real-time request not granted, continuing: %s", status.warnings.c_str());
  });
  NODELET_INFO("binloc: started (window %zu frames at %.0f Hz, strategy %s, LCM mirror %s)",
               maths.likelihood.window_s > 0 ? static_cast<std::size_t>(maths.likelihood.window_s * sample_rate_) : 0,
               sample_rate_, attributes.strategy, lcm_ ? "on" : "off");
}

// ------------------------------------------------------------------- in ports

void BinlocNodelet::audioCallback(const binloc_msgs::BinauralAudio::ConstPtr& msg) {
  const std::int64_t arrival = monotonicNowNs();
  const std::size_t frames = msg->channel_count ? msg->samples.size() / msg->channel_count : 0;
  if (msg->channel_count != 2 || msg->samples.size() % 2 != 0) {
    ++refused_chunks_;
    NODELET_ERROR_THROTTLE(5.0,
                           "binloc: audio has %u channels and %zu samples; the component needs 2 channels "
                           "(left, right) interleaved; chunk ignored",
                           msg->channel_count, msg->samples.size());
    return;
  }
  if (!(std::abs(msg->sample_rate - sample_rate_) <= 1e-6 * sample_rate_)) {  // NaN too
    ++refused_chunks_;
    NODELET_ERROR_THROTTLE(5.0,
                           "binloc: audio at %.1f Hz but the component runs at %.1f Hz: set its sample_rate "
                           "parameter to the capture rate; chunk ignored",
                           msg->sample_rate, sample_rate_);
    return;
  }
  if (frames > AudioChunk::kMaxFrames) {
    ++refused_chunks_;
    NODELET_ERROR_THROTTLE(5.0,
                           "binloc: audio chunk of %zu frames exceeds the component's %zu; use shorter "
                           "chunks; chunk ignored",
                           frames, AudioChunk::kMaxFrames);
    return;
  }
  if (refused_chunks_ > 0) {
    NODELET_INFO("binloc: audio accepted again (%u channels at %.1f Hz) after %llu refused chunks", msg->channel_count,
                 msg->sample_rate, static_cast<unsigned long long>(refused_chunks_));
    refused_chunks_ = 0;
  }
  AudioChunk* slot = component_->beginAudio();
  if (!slot) {
    NODELET_WARN_THROTTLE(5.0, "binloc: every audio slot is in flight (task thread stalled?); chunk dropped");
    return;
  }
  slot->stamp = msg->header.stamp.toSec();
  slot->arrival_ns = arrival;
  slot->first_sample_index = msg->first_sample_index;
  slot->xrun_count = msg->xrun_count;
  slot->frames = static_cast<std::uint32_t>(frames);
  std::memcpy(slot->samples, msg->samples.data(), msg->samples.size() * sizeof(float));
  component_->commitAudio();
  // The head pose at the chunk's first sample and at its last: the filter interpolates between
  // them at the window centres.
  pushHeadPose(msg->header.stamp);
  pushHeadPose(msg->header.stamp + ros::Duration(static_cast<double>(frames) / sample_rate_));
}

void BinlocNodelet::pushHeadPose(const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  try {
    t = tf_buffer_->lookupTransform(frames_.odom, frames_.head, stamp);
  } catch (const tf2::ExtrapolationException&) {
    // Not yet known at that time (tf arrives later than audio): keep the newest pose; the
    // filter holds it within tf_tolerance and raises e_no_tf beyond.
    try {
      t = tf_buffer_->lookupTransform(frames_.odom, frames_.head, ros::Time(0));
    } catch (const tf2::TransformException&) {
      return;
    }
  } catch (const tf2::TransformException&) {
    return;  // unknown: e_no_tf if a window needs it
  }
  const double s = t.header.stamp.toSec();
  if (s <= last_pose_stamp_ && !t.header.stamp.isZero()) return;
  StampedPose pose;
  // A static transform has stamp 0: it holds at any time, so stamp it now.
  pose.stamp = t.header.stamp.isZero() ? stamp.toSec() : s;
  pose.pose.x = t.transform.translation.x;
  pose.pose.y = t.transform.translation.y;
  pose.pose.yaw = tf2::getYaw(t.transform.rotation);
  last_pose_stamp_ = pose.stamp;
  component_->pushPose(pose);
}

void BinlocNodelet::jointStateCallback(const sensor_msgs::JointState::ConstPtr& msg) {
  // The head's joints (controller.joints) by name; a driver may publish them in several
  // messages, each updating its own joints. Other joints are not the component's business.
  bool ours = false;
  {
    std::lock_guard<std::mutex> lock(neck_mutex_);
    for (std::size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i) {
      if (std::find(joint_names_.begin(), joint_names_.end(), msg->name[i]) == joint_names_.end()) continue;
      const double velocity = i < msg->velocity.size() ? msg->velocity[i] : 0.0;
      int k = joint_state_.find(msg->name[i].c_str());
      if (k < 0 && joint_state_.add(msg->name[i].c_str())) k = static_cast<int>(joint_state_.count) - 1;
      if (k < 0) continue;  // not reached: controller.joints fit the array (validateJoints)
      joint_state_.position[k] = msg->position[i];
      joint_state_.velocity[k] = velocity;
      ours = true;
    }
    if (ours) component_->setJoints(joint_state_, neck_fault_, neck_state_.c_str());
  }
  if (ours) publishNeckLcm();
}

void BinlocNodelet::diagnosticsCallback(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
  for (const diagnostic_msgs::DiagnosticStatus& s : msg->status) {
    if (s.name.find(neck_diagnostic_) == std::string::npos || s.name.find("binloc:") != std::string::npos) continue;
    std::lock_guard<std::mutex> lock(neck_mutex_);
    neck_fault_ = s.level >= diagnostic_msgs::DiagnosticStatus::ERROR;
    neck_state_ = s.name + ": " + s.message;
    component_->setJoints(joint_state_, neck_fault_, neck_state_.c_str());
  }
}

// ------------------------------------------------------------------- services

void BinlocNodelet::goalCallback(Server::GoalHandle goal) {
  const binloc_msgs::LocalizeGoal& g = *goal.getGoal();
  LocalizeGoal request;
  std::string error;
  if (g.strategy.size() >= kNameSize) {
    error = "e_bad_param: strategy name too long";
  } else {
    std::snprintf(request.strategy, kNameSize, "%s", g.strategy.c_str());
    request.entropy_threshold = g.entropy_threshold;
    request.timeout = g.timeout;
  }
  std::lock_guard<std::mutex> lock(goals_mutex_);
  const std::uint32_t id = error.empty() ? component_->localize(request, &error) : 0;
  if (id == 0) {
    binloc_msgs::LocalizeResult result;
    result.success = false;
    result.exception = "e_bad_param";
    result.detail = error;
    goal.setRejected(result, error);
    return;
  }
  goal.setAccepted();
  goals_.accept(id, goal);
}

void BinlocNodelet::cancelCallback(Server::GoalHandle goal) {
  std::lock_guard<std::mutex> lock(goals_mutex_);
  for (const std::uint32_t instance : goals_.cancel(goal)) component_->interruptLocalize(instance);
}

bool BinlocNodelet::stopService(binloc_msgs::Stop::Request&, binloc_msgs::Stop::Response& res) {
  {
    std::lock_guard<std::mutex> lock(goals_mutex_);
    goals_.stopAll();
  }
  component_->interruptLocalize(0);
  res.ok = true;
  res.message = "Localize interrupted; the motion command goes to zero";
  return true;
}

bool BinlocNodelet::resetService(binloc_msgs::Reset::Request&, binloc_msgs::Reset::Response& res) {
  component_->reset();
  res.ok = true;
  res.message = "posterior forgotten; the filter self-initialises from the next active windows";
  return true;
}

bool BinlocNodelet::setStrategyService(binloc_msgs::SetStrategy::Request& req,
                                       binloc_msgs::SetStrategy::Response& res) {
  Attributes a = component_->attributes();
  std::string error;
  if (setStrategyName(a, req.strategy, &error)) error = component_->setAttributes(a);
  res.ok = error.empty();
  res.message = res.ok ? "strategy " + req.strategy : error;
  return true;
}

bool BinlocNodelet::setParamService(binloc_msgs::SetParam::Request& req, binloc_msgs::SetParam::Response& res) {
  Attributes a = component_->attributes();
  std::string error;
  if (setNumericAttribute(a, req.name, req.value, &error)) error = component_->setAttributes(a);
  res.ok = error.empty();
  res.message = res.ok ? req.name + " = " + std::to_string(req.value) : error;
  return true;
}

// ------------------------------------------------------------------- out ports

void BinlocNodelet::publisherLoop() {
  binloc_msgs::AzimuthLikelihood likelihood;
  binloc_msgs::ComponentState state;
  ActivityEvent event;
  while (running_) {
    component_->waitForCycle(100000000);
    if (component_->likelihoodPort().fetch()) {
      toMsg(component_->likelihoodPort().front(), frames_.head, &likelihood);
      likelihood_pub_.publish(likelihood);
    }
    if (component_->posteriorPort().fetch()) publishPosterior(component_->posteriorPort().front());
    if (component_->commandPort().fetch()) publishCommand(component_->commandPort().front());
    while (component_->nextEvent(&event)) finishGoal(event);
    if (component_->statePort().fetch()) {
      last_state_ = component_->statePort().front();
      running_instance_ = last_state_.activity_instance;
      toMsg(last_state_, &state);
      state_pub_.publish(state);
      timing_.stateRead(last_state_);
      if (last_state_.paused_on) publishFeedback();  // no posterior comes while the audio or tf is out
    }
    diagnostics_->update();
  }
}

void BinlocNodelet::publishPosterior(const PosteriorPort& port) {
  auto msg = boost::make_shared<binloc_msgs::Posterior>();
  toMsg(port, frames_.head, msg.get());
  posterior_pub_.publish(msg);
  binloc_lcm::posterior_t lcm_msg;
  if (lcm_) {
    toLcm(port, &lcm_msg);
    std::lock_guard<std::mutex> lock(lcm_mutex_);
    lcm_->publish(kPosteriorChannel, &lcm_msg);
  }
  timing_.posteriorPublished(port.header, monotonicNowNs());

  head_path_.push_back(port.head_in_odom);
  if (head_path_.size() > max_path_) head_path_.pop_front();
  markers_pub_.publish(markers(port, frames_, head_path_));
  // The source point and frame follow the first track: the filter's only one until several
  // sources are tracked (issue 16).
  if (port.track_count > 0 && port.tracks[0].initialised) {
    const TrackValue& track = port.tracks[0];
    geometry_msgs::PointStamped source;
    source.header = msg->header;
    source.point.x = track.mean[0];
    source.point.y = track.mean[1];
    source_pub_.publish(source);
    const Eigen::Vector2d world = port.head_in_odom.transform(Eigen::Vector2d(track.mean[0], track.mean[1]));
    geometry_msgs::TransformStamped t;
    t.header.stamp = msg->header.stamp;
    t.header.frame_id = frames_.odom;
    t.child_frame_id = frames_.source;
    t.transform.translation.x = world.x();
    t.transform.translation.y = world.y();
    t.transform.rotation.w = 1.0;
    tf_broadcaster_->sendTransform(t);
  }

  feedback_.entropy = goalEntropy(port);
  feedback_.estimate = *msg;
  publishFeedback();
}

void BinlocNodelet::publishFeedback() {
  // To the goal that runs now: the newest estimate, and the outage it is paused on.
  feedback_.paused_on = last_state_.paused_on.name();
  feedback_.paused_for = last_state_.paused_for;
  std::lock_guard<std::mutex> lock(goals_mutex_);
  if (Server::GoalHandle* running = goals_.find(last_state_.activity_instance)) running->publishFeedback(feedback_);
}

void BinlocNodelet::publishCommand(const CommandPort& port) {
  geometry_msgs::Twist twist;
  twist.linear.x = port.base_vx;
  twist.linear.y = port.base_vy;
  twist.angular.z = port.base_wz;
  cmd_vel_pub_.publish(twist);
  binloc_msgs::NeckCommand neck;
  neck.header.stamp = ros::Time::now();
  toMsg(port, &neck);
  neck_pub_.publish(neck);
  if (lcm_) {
    binloc_lcm::motion_command_t lcm_msg;
    toLcm(port, &lcm_msg);
    std::lock_guard<std::mutex> lock(lcm_mutex_);
    lcm_->publish(kCommandChannel, &lcm_msg);
  }
  timing_.commandPublished(port.header, monotonicNowNs());
}

void BinlocNodelet::publishNeckLcm() {
  if (!lcm_) return;
  binloc_lcm::neck_state_t msg;
  {
    std::lock_guard<std::mutex> lock(neck_mutex_);
    msg.utime = static_cast<int64_t>(std::llround(ros::WallTime::now().toSec() * 1e6));
    msg.joint_count = static_cast<int32_t>(joint_state_.count);
    msg.name = jointNames(joint_state_);
    msg.position.assign(joint_state_.position.begin(), joint_state_.position.begin() + joint_state_.count);
    msg.velocity.assign(joint_state_.velocity.begin(), joint_state_.velocity.begin() + joint_state_.count);
    msg.drive_state = neck_state_;
    msg.fault = neck_fault_;
  }
  std::lock_guard<std::mutex> lock(lcm_mutex_);
  lcm_->publish(kNeckChannel, &msg);
}

void BinlocNodelet::finishGoal(const ActivityEvent& event) {
  std::lock_guard<std::mutex> lock(goals_mutex_);
  Server::GoalHandle goal;
  GoalOutcome outcome;
  if (!goals_.finish(event, goal, outcome)) return;
  binloc_msgs::LocalizeResult result;
  toMsg(event.estimate, frames_.head, &result.estimate);
  result.success = outcome.verdict == GoalOutcome::Verdict::kSucceeded;
  result.exception = event.exception.name();
  result.detail = outcome.detail;
  if (outcome.verdict == GoalOutcome::Verdict::kSucceeded) {
    goal.setSucceeded(result, outcome.text);
  } else if (outcome.verdict == GoalOutcome::Verdict::kAborted) {
    goal.setAborted(result, outcome.text);
  } else {
    goal.setCanceled(result, outcome.text);
  }
}

// ------------------------------------------------------------------- diagnostics

void BinlocNodelet::checkCommandWriters(const ros::WallTimerEvent&) {
  // ROS 1 lets any node publish on any topic: two writers of a command topic fight over the
  // robot, a configuration error to report while our goal commands it (idle, a teleop may).
  std::string report;
  const std::uint32_t instance = running_instance_;
  if (instance != 0) {
    for (const std::string& topic : {cmd_vel_pub_.getTopic(), neck_pub_.getTopic()}) {
      std::string others;
      for (const std::string& node : publishersOf(topic))
        if (node != ros::this_node::getName()) others += (others.empty() ? "" : ", ") + node;
      if (!others.empty())
        report += (report.empty() ? "" : "; ") + others + " also publish(es) " + topic + " while goal " +
                  std::to_string(instance) + " runs";
    }
  }
  if (!report.empty()) {
    report += ": two writers of a command topic is a configuration error; stop or remap the other";
    NODELET_ERROR_THROTTLE(10.0, "binloc: %s", report.c_str());
  }
  std::lock_guard<std::mutex> lock(writers_mutex_);
  other_writers_ = report;
}

void BinlocNodelet::diagnoseLatency(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const PublishTiming::Latency posterior = timing_.posteriorLatency();
  if (posterior.count == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::STALE, "no posterior yet");
    return;
  }
  const double p99 = posterior.p99;
  status.summaryf(p99 <= 0.005 ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::WARN,
                  "audio-to-posterior p99 %.2f ms", p99 * 1e3);
  status.add("audio-to-posterior p50 (ms)", posterior.p50 * 1e3);
  status.add("audio-to-posterior p99 (ms)", p99 * 1e3);
  const PublishTiming::Latency command = timing_.commandLatency();
  if (command.count > 0) {
    status.add("audio-to-command p50 (ms)", command.p50 * 1e3);
    status.add("audio-to-command p99 (ms)", command.p99 * 1e3);
  }
}

}  // namespace binloc_core

PLUGINLIB_EXPORT_CLASS(binloc_core::BinlocNodelet, nodelet::Nodelet)
