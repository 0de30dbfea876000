#pragma once
// The exploration measurement model of stage 3: the interaural time difference (ITD) of a
// point source in the horizontal plane, Woodworth-Schlosberg ray model of a rigid sphere in its
// finite-distance form, with the corrections of Aaronson & Hartmann (JASA 135, 817-823, 2014)
// that matter for the seed paper's 0.5-1.5 kHz band:
//  - Finite distance: each ear's path is the straight line when the ear is visible from the
//    source, else the tangent from the source plus the arc from the tangent point to the ear;
//    so the ITD depends on range near the head.
//  - Both paths around the head: the shadowed ear hears the wave that creeps round the front
//    and the one that creeps round the back. Woodworth keeps only the shorter, which puts a cusp
//    at the interaural axis; the ITD of a real head is flat there (front/back symmetry). The two
//    arrivals are combined into a phase delay weighted by exp(-extra path / two_path_length),
//    which removes the cusp and makes g smooth (needed by the AutoDiff gradient).
//  - Frequency: Woodworth is the high-frequency limit; below ~1.5 kHz the ITD of a sphere is
//    larger (up to 3/2 at very low frequency, Kuhn 1977). One factor scales the model to the
//    analysis band.
// The stages use the model fitted to the HRTF set that is loaded (itd_fit.h). The defaults are
// that fit for the MIT KEMAR HRIRs (test/control/test_itd_model.cpp checks it), for tools and
// tests that have no HRTF set: head_radius from the broadband interaural delays with the plain
// model; then the frequency factor and two-path length from the interaural phase delay over
// 0.5-1.5 kHz.
// Sign: ITD = t_right - t_left, seconds, > 0 for a source on the left (+y).
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <unsupported/Eigen/AutoDiff>

#include "binloc/common/param_table.h"
#include "binloc/rt/angles.h"

namespace binloc {

/// atan2 for double and for fixed-size AutoDiffScalars. Eigen 3.4's own AutoDiff atan2 returns
/// a dynamic-size derivative, i.e. a heap allocation per call, which the real-time control
/// task must not make; here d atan2(a, b) = (b da - a db) / (a^2 + b^2) keeps the caller's type.
inline double atan2NoAlloc(double a, double b) { return std::atan2(a, b); }

template <typename DerA, typename DerB>
auto atan2NoAlloc(const Eigen::AutoDiffScalar<DerA>& a, const Eigen::AutoDiffScalar<DerB>& b) {
  using Derivative = typename Eigen::internal::remove_all<DerA>::type::PlainObject;
  const double av = a.value(), bv = b.value(), r2 = av * av + bv * bv;
  Derivative d = Derivative::Zero(a.derivatives().size());
  if (r2 > 0.0) d = (bv * a.derivatives() - av * b.derivatives()) / r2;  // else: no direction
  return Eigen::AutoDiffScalar<Derivative>(std::atan2(av, bv), d);
}

struct ItdModelParams {
  double head_radius = 0.0830;     ///< m, effective radius fitted to KEMAR broadband ITDs
  double speed_of_sound = 343.0;   ///< m/s
  double frequency_factor = 1.15;  ///< band ITD / high-frequency ITD (KEMAR, 0.5-1.5 kHz)
  double two_path_length = 0.05;   ///< m; 0 keeps only the shorter path (classic Woodworth)

  /// Empty when valid, otherwise one line naming every bad parameter.
  std::string validate() const;
  /// The `itd` map of the `controller` section.
  static const ParamTable<ItdModelParams>& table();
};

class ItdModel {
 public:
  explicit ItdModel(const ItdModelParams& params = {});

  const ItdModelParams& params() const { return params_; }

  /// ITD (s) of a source at head-frame position (x, y). Sources closer than 1.05 radii are
  /// treated as on that sphere. T is double or an Eigen AutoDiffScalar.
  template <typename T>
  T itd(const T& x, const T& y) const {
    using std::abs;
    using std::sqrt;
    const double a = params_.head_radius;
    T r = sqrt(x * x + y * y);
    if (r < 1.05 * a) r = T(1.05 * a);  // inside the head: no information, zero derivative
    // Angle between the source direction and each ear's direction (left ear +y, right ear -y).
    const T alpha_left = atan2NoAlloc(abs(x), y);
    const T alpha_right = kPi - alpha_left;  // = atan2(|x|, -y)
    return params_.frequency_factor * (earPath(alpha_right, r) - earPath(alpha_left, r)) / params_.speed_of_sound;
  }

  double itd(const Eigen::Vector2d& s) const { return itd(s.x(), s.y()); }

 private:
  /// Ray length from a source at range r to an ear at angle alpha in [0, pi] from the source
  /// direction, combining the short and the long way round the head.
  template <typename T>
  T earPath(const T& alpha, const T& r) const {
    using std::acos;
    using std::cos;
    using std::exp;
    using std::sqrt;
    const double a = params_.head_radius;
    const T tangent_angle = acos(a / r);  // ears within it are visible
    const T tangent = sqrt(r * r - a * a);
    const T shorter = alpha <= tangent_angle ? T(sqrt(r * r + a * a - 2.0 * a * r * cos(alpha)))
                                             : T(tangent + a * (alpha - tangent_angle));
    if (params_.two_path_length <= 0.0) return shorter;
    const T longer = tangent + a * (2.0 * kPi - alpha - tangent_angle);
    const T w = exp(-(longer - shorter) / params_.two_path_length);
    return (shorter + w * longer) / (1.0 + w);
  }

  ItdModelParams params_;
};

}  // namespace binloc
