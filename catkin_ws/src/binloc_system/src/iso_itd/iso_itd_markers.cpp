// iso_itd_markers: curves of equal interaural time difference around the head, in the manner of
// the seed paper's Figure 1, for rviz (optional layer of inspect.launch and sim.launch). The ITD
// is the component's own exploration model (binloc::ItdModel: finite-distance Woodworth-
// Schlosberg fitted to the same HRTF file, fitItdModel), so the curves show what the controller believes: an ITD
// measurement puts the source on one such curve, in front OR behind (the model is front/back
// symmetric), and at close range the curves bend, which is why moving reveals the range.
//
// Parameters (private): levels_us (ITD levels, microseconds; -600..600 by 150), min_range
// (0.15 m), max_range (3 m), range_step (0.02 m), frame (head), hrtf (the component's SOFA file;
// MIT KEMAR), band_low_hz and band_high_hz (stage 1's band; 500, 1500).
// Publishes ~markers (visualization_msgs/MarkerArray, latched, and again every second, because
// rviz drops markers whose frame it does not know yet, e.g. before a bag's tf has played): one
// LINE_STRIP per level and side, stamped 0 so that rviz draws them on the newest head pose.
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <memory>
#include <vector>

#include "binloc/control/itd_fit.h"

namespace {

/// Azimuth in [0, pi/2] at which a source at range r has the ITD `level` (>= 0, left side), or
/// a negative value when no azimuth reaches it. The ITD grows with the azimuth on [0, pi/2].
double azimuthOfItd(const binloc::ItdModel& model, double r, double level) {
  auto itd = [&](double theta) { return model.itd(r * std::cos(theta), r * std::sin(theta)); };
  double lo = 0.0, hi = M_PI / 2;
  if (level > itd(hi)) return -1.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (itd(mid) < level ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

visualization_msgs::Marker curve(const std::string& frame, int id, double level_us) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;  // stamp 0: the newest transform
  m.ns = "iso_itd";
  m.id = id;
  m.type = visualization_msgs::Marker::LINE_STRIP;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = 0.008;
  // left-leading ITDs (source on the left) bluish, right-leading reddish, zero grey
  const float s = static_cast<float>(std::min(1.0, std::abs(level_us) / 700.0));
  m.color.r = level_us < 0 ? 0.5f + 0.5f * s : 0.5f - 0.3f * s;
  m.color.g = 0.5f - 0.2f * s;
  m.color.b = level_us > 0 ? 0.5f + 0.5f * s : 0.5f - 0.3f * s;
  m.color.a = 0.6f;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "iso_itd_markers");
  ros::NodeHandle pnh("~");
  std::vector<double> levels_us;
  pnh.param("levels_us", levels_us, std::vector<double>{-600, -450, -300, -150, 0, 150, 300, 450, 600});
  double min_range = 0.15, max_range = 3.0, step = 0.02;
  std::string frame = "head";
  pnh.param("min_range", min_range, min_range);
  pnh.param("max_range", max_range, max_range);
  pnh.param("range_step", step, step);
  pnh.param("frame", frame, frame);
  if (!(min_range > 0.0 && max_range > min_range && step > 0.0)) {
    ROS_FATAL("iso_itd_markers: need 0 < min_range < max_range and range_step > 0; no curves drawn");
    return 1;
  }
  std::string hrtf = binloc::kDefaultSofaPath;
  double band_low = 500.0, band_high = 1500.0;
  pnh.param("hrtf", hrtf, hrtf);
  pnh.param("band_low_hz", band_low, band_low);
  pnh.param("band_high_hz", band_high, band_high);
  std::unique_ptr<binloc::ItdModel> fitted;
  try {
    fitted = std::make_unique<binloc::ItdModel>(
        binloc::fitItdModel(binloc::HrtfSet::load(hrtf, 5.0), band_low, band_high).params);
  } catch (const std::exception& e) {
    ROS_FATAL("iso_itd_markers: %s; set ~hrtf to the component's SOFA file", e.what());
    return 1;
  }
  const binloc::ItdModel& model = *fitted;
  visualization_msgs::MarkerArray out;
  int id = 0;
  for (double level_us : levels_us) {
    const double side = level_us < 0 ? -1.0 : 1.0;  // the model is left/right antisymmetric
    for (double front : {1.0, -1.0}) {              // and front/back symmetric
      visualization_msgs::Marker m = curve(frame, id++, level_us);
      for (double r = min_range; r <= max_range + 1e-9; r += step) {
        const double theta = azimuthOfItd(model, r, std::abs(level_us) * 1e-6);
        if (theta < 0.0) continue;  // this ITD is not reached this close to the head
        geometry_msgs::Point p;
        p.x = front * r * std::cos(theta);
        p.y = side * r * std::sin(theta);
        m.points.push_back(p);
      }
      if (m.points.size() >= 2) out.markers.push_back(m);
    }
  }
  ros::Publisher pub = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  ROS_INFO("iso_itd_markers: %zu curves in %s for %zu ITD levels", out.markers.size(), frame.c_str(), levels_us.size());
  ros::WallRate rate(1.0);  // wall time: a paused bag's clock must not stop the republishing
  while (ros::ok()) {
    pub.publish(out);
    rate.sleep();
  }
  return 0;
}
