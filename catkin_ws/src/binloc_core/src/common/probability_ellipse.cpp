#include "binloc/common/probability_ellipse.h"

#include <algorithm>
#include <cmath>

namespace binloc {

ProbabilityEllipse probabilityEllipse(const Eigen::Matrix2d& cov, double mass) {
  // Closed-form eigen-decomposition of the symmetric 2x2 [[a, b], [b, c]].
  const double a = cov(0, 0), b = 0.5 * (cov(0, 1) + cov(1, 0)), c = cov(1, 1);
  const double mean = 0.5 * (a + c), diff = 0.5 * (a - c);
  const double root = std::sqrt(diff * diff + b * b);
  const double l1 = std::max(mean + root, 0.0), l2 = std::max(mean - root, 0.0);
  const double k = -2.0 * std::log(1.0 - mass);  // chi-square(2) quantile
  ProbabilityEllipse e;
  e.a = std::sqrt(k * l1);
  e.b = std::sqrt(k * l2);
  e.yaw = 0.5 * std::atan2(2.0 * b, a - c);
  return e;
}

}  // namespace binloc
