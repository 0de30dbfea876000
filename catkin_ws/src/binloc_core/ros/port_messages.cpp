#include "port_messages.h"

#include "binloc/common/probability_ellipse.h"

#include <tf2/LinearMath/Quaternion.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

namespace binloc_core {

using namespace binloc::component;

namespace {
ros::Time rosTime(double stamp) { return stamp > 0.0 ? ros::Time(stamp) : ros::Time(); }

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  geometry_msgs::Quaternion out;
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  out.w = q.w();
  return out;
}

visualization_msgs::Marker marker(const std::string& frame, const ros::Time& stamp, const char* ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

void colour(visualization_msgs::Marker& m, float r, float g, float b, float a) {
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
}
}  // namespace

void toMsg(const LikelihoodPort& port, const std::string& head_frame, binloc_msgs::AzimuthLikelihood* msg) {
  msg->header.seq = static_cast<uint32_t>(port.header.seq);
  msg->header.stamp = rosTime(port.header.stamp);
  msg->header.frame_id = head_frame;
  msg->azimuth.assign(port.azimuth.begin(), port.azimuth.begin() + port.count);
  msg->log_likelihood.assign(port.log_likelihood.begin(), port.log_likelihood.begin() + port.count);
  msg->best_azimuth = port.best_azimuth;
  msg->peak_azimuth.assign(port.peak_azimuth.begin(), port.peak_azimuth.begin() + port.peak_count);
  msg->peak_log_likelihood.assign(port.peak_log_likelihood.begin(), port.peak_log_likelihood.begin() + port.peak_count);
  msg->active = port.active;
  msg->statistic = port.statistic;
  msg->threshold = port.threshold;
  msg->noise_variance = port.noise_variance;
}

namespace {
// The fields binloc_msgs/Track and its LCM mirror binloc_lcm::track_t share by name; each
// writes its hypotheses in its own layout.
template <class TrackMsg>
void copyTrackFields(const TrackValue& track, TrackMsg* msg) {
  msg->id = static_cast<decltype(msg->id)>(track.id);
  msg->initialised = track.initialised;
  std::copy(track.mean, track.mean + 2, std::begin(msg->mean));
  std::copy(track.cov, track.cov + 4, std::begin(msg->covariance));
  msg->entropy = track.entropy;
  msg->azimuth = track.azimuth;
  msg->range = track.range;
  msg->most_probable = static_cast<decltype(msg->most_probable)>(track.most_probable);
  msg->front_back_resolved = track.front_back_resolved;
}

void toMsg(const TrackValue& track, binloc_msgs::Track* msg) {
  copyTrackFields(track, msg);
  msg->hypotheses.resize(track.count);
  for (std::size_t i = 0; i < track.count; ++i) {
    const HypothesisValue& h = track.hypotheses[i];
    msg->hypotheses[i].weight = h.weight;
    std::copy(h.mean, h.mean + 2, msg->hypotheses[i].mean.begin());
    std::copy(h.cov, h.cov + 4, msg->hypotheses[i].covariance.begin());
  }
}

void toLcm(const TrackValue& track, binloc_lcm::track_t* msg) {
  copyTrackFields(track, msg);
  msg->hypothesis_count = static_cast<int32_t>(track.count);
  msg->weight.resize(track.count);
  msg->mean_x.resize(track.count);
  msg->mean_y.resize(track.count);
  msg->cov.resize(track.count);
  for (std::size_t i = 0; i < track.count; ++i) {
    const HypothesisValue& h = track.hypotheses[i];
    msg->weight[i] = h.weight;
    msg->mean_x[i] = h.mean[0];
    msg->mean_y[i] = h.mean[1];
    msg->cov[i].assign(h.cov, h.cov + 4);
  }
}
}  // namespace

void toMsg(const PosteriorPort& port, const std::string& head_frame, binloc_msgs::Posterior* msg) {
  msg->header.seq = static_cast<uint32_t>(port.header.seq);
  msg->header.stamp = rosTime(port.header.stamp);
  msg->header.frame_id = head_frame;
  msg->tracks.resize(port.track_count);
  for (std::size_t i = 0; i < port.track_count; ++i) toMsg(port.tracks[i], &msg->tracks[i]);
}

void toMsg(const StatePort& port, binloc_msgs::ComponentState* msg) {
  msg->header.seq = static_cast<uint32_t>(port.header.seq);
  msg->header.stamp = ros::Time::now();
  msg->tasks.resize(port.task_count);
  for (std::size_t i = 0; i < port.task_count; ++i) {
    const binloc::rt::TaskStats& t = port.tasks[i];
    binloc_msgs::TaskState& m = msg->tasks[i];
    m.name = t.name;
    m.period = t.period_ns * 1e-9;
    m.cycles = t.cycles;
    m.deadline_misses = t.deadline_misses;
    m.compute_last = t.compute_last_ns * 1e-9;
    m.compute_max = t.compute_max_ns * 1e-9;
    m.compute_mean = t.compute_mean_ns * 1e-9;
    m.jitter_last = t.jitter_last_ns * 1e-9;
    m.jitter_max = t.jitter_max_ns * 1e-9;
  }
  msg->activities.clear();
  if (port.codel != CodelState::kEther) {
    binloc_msgs::ActivityState a;
    a.name = port.activity;
    a.instance = port.activity_instance;
    a.codel = codelStateName(port.codel);
    a.paused_on = port.paused_on.name();
    a.pause_detail = port.paused_on.detail;
    a.paused_for = port.paused_for;
    msg->activities.push_back(a);
  }
  msg->last_exception = port.last_exception.name();
  msg->last_exception_detail = port.last_exception.detail;
  msg->strategy = port.strategy;
  msg->windows = port.windows;
  msg->filter_steps = port.filter_steps;
  msg->audio_gaps = port.audio_gaps;
  msg->activity_pauses = port.pauses;
  msg->audio_dropped_chunks = port.audio_dropped_chunks;
  msg->late_chunk_waits = port.late_chunk_waits;
  msg->audio_age = port.audio_age;
  msg->nonfinite_chunks = port.nonfinite_chunks;
  msg->nonfinite_samples = port.nonfinite_samples;
  msg->nonfinite_windows = port.nonfinite_windows;
  msg->silent_windows = port.silent_windows;
  msg->nonfinite_inputs = port.nonfinite_inputs;
  msg->posterior_rejections = port.posterior_rejections;
  const binloc::FilterHealth& f = port.filter;
  msg->filter_invalid_likelihood_points = f.invalid_likelihood_points;
  msg->filter_rejected_components = f.rejected_components;
  msg->filter_rejected_motions = f.rejected_motions;
  msg->filter_failed_innovations = f.failed_innovations;
  msg->filter_failed_downdates = f.failed_downdates;
  msg->filter_dropped_hypotheses = f.dropped_hypotheses;
  msg->filter_skipped_updates = f.skipped_updates;
  msg->filter_resets = f.resets;
  msg->filter_outlier_windows = f.outlier_windows;
  msg->filter_reinitialisations = f.reinitialisations;
  msg->head_pose_known = port.head_pose_known;
  msg->neck_fault = port.neck_fault;
  msg->sched_fifo = port.fifo;
  msg->memory_locked = port.memory_locked;
}

void toLcm(const PosteriorPort& port, binloc_lcm::posterior_t* msg) {
  msg->utime = static_cast<int64_t>(std::llround(port.header.stamp * 1e6));
  msg->track_count = static_cast<int32_t>(port.track_count);
  msg->tracks.resize(port.track_count);
  for (std::size_t i = 0; i < port.track_count; ++i) toLcm(port.tracks[i], &msg->tracks[i]);
}

std::vector<std::string> jointNames(const binloc::JointArray& joints) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < joints.count; ++i) names.emplace_back(joints.nameOf(i));
  return names;
}

void toLcm(const CommandPort& port, binloc_lcm::motion_command_t* msg) {
  msg->utime = static_cast<int64_t>(std::llround(ros::WallTime::now().toSec() * 1e6));
  msg->base_vx = port.base_vx;
  msg->base_vy = port.base_vy;
  msg->base_wz = port.base_wz;
  msg->joint_count = static_cast<int32_t>(port.joints.count);
  msg->joint_name = jointNames(port.joints);
  msg->joint_velocity.assign(port.joints.velocity.begin(), port.joints.velocity.begin() + port.joints.count);
  msg->strategy = port.strategy;
}

void toMsg(const CommandPort& port, binloc_msgs::NeckCommand* msg) {
  msg->name = jointNames(port.joints);
  msg->mode.assign(port.joints.count, binloc_msgs::NeckCommand::VELOCITY);
  msg->velocity.assign(port.joints.velocity.begin(), port.joints.velocity.begin() + port.joints.count);
  msg->position.assign(port.joints.count, 0.0);  // not used in VELOCITY mode
}

visualization_msgs::MarkerArray markers(const PosteriorPort& port, const Frames& frames,
                                        const std::deque<binloc::Pose2>& head_path) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  const ros::Time stamp = rosTime(port.header.stamp);
  Marker clear;
  clear.action = Marker::DELETEALL;  // hypotheses come and go: redraw everything
  out.markers.push_back(clear);

  Marker head = marker(frames.head, stamp, "head", 0, Marker::ARROW);
  head.scale.x = 0.3;
  head.scale.y = head.scale.z = 0.05;
  colour(head, 0.2f, 0.2f, 0.9f, 1.0f);
  out.markers.push_back(head);
  Marker ears = marker(frames.head, stamp, "head", 1, Marker::SPHERE_LIST);
  ears.scale.x = ears.scale.y = ears.scale.z = 0.04;
  colour(ears, 0.9f, 0.6f, 0.2f, 1.0f);
  for (double side : {0.0875, -0.0875}) {
    geometry_msgs::Point p;
    p.y = side;
    ears.points.push_back(p);
  }
  out.markers.push_back(ears);

  int hypothesis_id = 0;
  for (std::size_t k = 0; k < port.track_count; ++k) {
    const TrackValue& track = port.tracks[k];
    double max_weight = 0.0;
    for (std::size_t i = 0; i < track.count; ++i) max_weight = std::max(max_weight, track.hypotheses[i].weight);
    for (std::size_t i = 0; i < track.count; ++i) {
      const HypothesisValue& h = track.hypotheses[i];
      const binloc::ProbabilityEllipse e = binloc::probabilityEllipse(Eigen::Map<const Eigen::Matrix2d>(h.cov), 0.99);
      Marker m = marker(frames.head, stamp, "hypotheses", hypothesis_id++, Marker::CYLINDER);
      m.pose.position.x = h.mean[0];
      m.pose.position.y = h.mean[1];
      m.pose.orientation = yawQuaternion(e.yaw);
      m.scale.x = std::max(2.0 * e.a, 1e-3);
      m.scale.y = std::max(2.0 * e.b, 1e-3);
      m.scale.z = 0.01;
      colour(m, 0.1f, 0.8f, 0.2f, static_cast<float>(0.1 + 0.8 * (max_weight > 0.0 ? h.weight / max_weight : 0.0)));
      out.markers.push_back(m);
    }
    if (!track.initialised) continue;
    Marker est = marker(frames.head, stamp, "estimate", static_cast<int>(k), Marker::SPHERE);
    est.pose.position.x = track.mean[0];
    est.pose.position.y = track.mean[1];
    est.scale.x = est.scale.y = est.scale.z = 0.1;
    colour(est, 0.9f, 0.1f, 0.1f, 1.0f);
    out.markers.push_back(est);
    Marker text = marker(frames.head, stamp, "entropy", static_cast<int>(k), Marker::TEXT_VIEW_FACING);
    text.pose.position.z = 0.4 + 0.15 * static_cast<double>(k);  // one line per track, stacked
    text.scale.z = 0.12;
    colour(text, 1.0f, 1.0f, 1.0f, 1.0f);
    char line[96];
    std::snprintf(line, sizeof(line), "track %u: h = %.2f nats, %.0f deg, %.2f m", static_cast<unsigned>(track.id),
                  track.entropy, track.azimuth * 180.0 / M_PI, track.range);
    text.text = line;
    out.markers.push_back(text);
  }

  if (head_path.size() >= 2) {
    Marker path = marker(frames.odom, stamp, "path", 0, Marker::LINE_STRIP);
    path.scale.x = 0.02;
    colour(path, 0.6f, 0.6f, 0.9f, 0.8f);
    for (const binloc::Pose2& p : head_path) {
      geometry_msgs::Point q;
      q.x = p.x;
      q.y = p.y;
      path.points.push_back(q);
    }
    out.markers.push_back(path);
  }
  return out;
}

}  // namespace binloc_core
