#pragma once
// The ellipse of a 2-D Gaussian that holds a given probability mass: what rviz draws for every
// hypothesis and what a covariance display shows.
#include <Eigen/Core>

namespace binloc {

/// Semi-axes (a >= b >= 0, same unit as the mean) and the orientation of the major axis (rad,
/// from the frame's x axis, in (-pi/2, pi/2]).
struct ProbabilityEllipse {
  double a = 0.0, b = 0.0, yaw = 0.0;
};

/// The ellipse {x : x^T cov^-1 x <= k} with P(chi-square(2) <= k) = mass, i.e. k = -2 ln(1 - mass)
/// (mass 0.99 -> k = 9.21). `cov` is symmetrised; negative eigenvalues (rounding) count as zero.
ProbabilityEllipse probabilityEllipse(const Eigen::Matrix2d& cov, double mass);

}  // namespace binloc
