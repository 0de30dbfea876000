#include "binloc/common/probability_ellipse.h"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

namespace binloc {
namespace {

Eigen::Matrix2d rotated(double yaw, double var_major, double var_minor) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  return r * Eigen::Vector2d(var_major, var_minor).asDiagonal() * r.transpose();
}

TEST(ProbabilityEllipse, AxisAlignedCovarianceGivesTheChiSquareQuantileTimesTheDeviations) {
  const ProbabilityEllipse e = probabilityEllipse(Eigen::Vector2d(4.0, 1.0).asDiagonal(), 0.99);
  const double k = -2.0 * std::log(0.01);  // 9.2103...
  EXPECT_NEAR(e.a, std::sqrt(k) * 2.0, 1e-12);
  EXPECT_NEAR(e.b, std::sqrt(k) * 1.0, 1e-12);
  EXPECT_NEAR(e.yaw, 0.0, 1e-12);
}

TEST(ProbabilityEllipse, RecoversTheOrientationOfARotatedCovariance) {
  for (double yaw : {-1.2, -0.4, 0.3, 1.1}) {
    const ProbabilityEllipse e = probabilityEllipse(rotated(yaw, 0.09, 0.01), 0.5);
    EXPECT_NEAR(e.yaw, yaw, 1e-12) << yaw;
    const double k = -2.0 * std::log(0.5);
    EXPECT_NEAR(e.a, std::sqrt(k * 0.09), 1e-12);
    EXPECT_NEAR(e.b, std::sqrt(k * 0.01), 1e-12);
  }
}

TEST(ProbabilityEllipse, TheMajorAxisEndLiesOnTheMassContour) {
  // Independent check: the point a * (cos yaw, sin yaw) has Mahalanobis distance^2 = k, and
  // the axes agree with Eigen's eigen-solver.
  Eigen::Matrix2d cov;
  cov << 0.5, -0.2, -0.2, 0.3;
  const double mass = 0.9, k = -2.0 * std::log(1.0 - mass);
  const ProbabilityEllipse e = probabilityEllipse(cov, mass);
  const Eigen::Vector2d end = e.a * Eigen::Vector2d(std::cos(e.yaw), std::sin(e.yaw));
  EXPECT_NEAR(end.dot(cov.inverse() * end), k, 1e-12);
  const Eigen::Vector2d minor_end = e.b * Eigen::Vector2d(-std::sin(e.yaw), std::cos(e.yaw));
  EXPECT_NEAR(minor_end.dot(cov.inverse() * minor_end), k, 1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  EXPECT_NEAR(e.a, std::sqrt(k * eig.eigenvalues()(1)), 1e-12);
  EXPECT_NEAR(e.b, std::sqrt(k * eig.eigenvalues()(0)), 1e-12);
}

TEST(ProbabilityEllipse, ADegenerateCovarianceGivesAZeroMinorAxisNotNaN) {
  Eigen::Matrix2d line;  // all the variance along x = y, a rounding error below zero across
  line << 1.0, 1.0, 1.0, 1.0 - 1e-17;
  const ProbabilityEllipse e = probabilityEllipse(line, 0.99);
  EXPECT_TRUE(std::isfinite(e.b));
  EXPECT_GE(e.b, 0.0);
  EXPECT_NEAR(e.yaw, M_PI / 4.0, 1e-8);
}

}  // namespace
}  // namespace binloc
