#pragma once
// Angle helpers (radians), one header for both packages (the stages, the CAN drive's encoder
// counts). Azimuths follow REP-103 in the head frame: theta = atan2(y, x), 0 ahead, +pi/2 left,
// values in (-pi, pi]. In namespace binloc, as every stage uses them.
#include <cmath>

namespace binloc {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

inline double deg2rad(double deg) { return deg * kPi / 180.0; }
inline double rad2deg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  double w = std::remainder(a, kTwoPi);  // in [-pi, pi]
  if (w <= -kPi) w += kTwoPi;
  return w;
}

/// Smallest signed difference a - b, in (-pi, pi].
inline double angleDiff(double a, double b) { return wrapAngle(a - b); }

/// The front/back mirror of an azimuth about the interaural axis: theta -> pi - theta.
/// Interaural time differences cannot tell these two apart.
inline double frontBackMirror(double theta) { return wrapAngle(kPi - theta); }

}  // namespace binloc
