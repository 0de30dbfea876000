// The square-root UKF primitives against explicit covariance algebra and closed-form moments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "binloc/filter/sqrt_ukf.h"

using namespace binloc;

namespace {

Eigen::Matrix2d randomFactor(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix2d l;
  l << 0.2 + std::abs(u(rng)), 0.0, u(rng), 0.2 + std::abs(u(rng));
  return l;
}

double linearMeasurement(const Eigen::Vector2d& s) { return 0.3 * s.x() - 0.2 * s.y() + 0.1; }

}  // namespace

TEST(SqrtUkf, TriangulariseKeepsTheCovariance) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int k = 0; k < 100; ++k) {
    Eigen::Matrix2d a;
    a << u(rng), u(rng), u(rng), u(rng);
    const Eigen::Matrix2d l = triangularise(a);
    EXPECT_EQ(l(0, 1), 0.0);
    EXPECT_GE(l(0, 0), 0.0);
    EXPECT_GE(l(1, 1), 0.0);
    EXPECT_LT((l * l.transpose() - a * a.transpose()).norm(), 1e-12);
  }
}

TEST(SqrtUkf, CholUpdateAndDowndateMatchExplicitAlgebra) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Matrix2d l0 = randomFactor(rng);
    const Eigen::Vector2d v(u(rng), u(rng));
    Eigen::Matrix2d l = l0;
    ASSERT_TRUE(cholUpdate(l, v, 1.0));
    EXPECT_LT((l * l.transpose() - (l0 * l0.transpose() + v * v.transpose())).norm(), 1e-12);
    EXPECT_EQ(l(0, 1), 0.0);
    // Downdating by the same vector gives the original factor back.
    ASSERT_TRUE(cholUpdate(l, v, -1.0));
    EXPECT_LT((l - l0).norm(), 1e-12);
  }
  // A downdate that would make the matrix indefinite is refused.
  Eigen::Matrix2d l = Eigen::Matrix2d::Identity();
  EXPECT_FALSE(cholUpdate(l, Eigen::Vector2d(0.0, 1.5), -1.0));
}

TEST(SqrtUkf, WeightsReproduceMeanAndCovarianceOfTheGaussian) {
  // For any alpha, beta, kappa the sigma points have the Gaussian's mean and covariance.
  std::mt19937 rng(3);
  SqrtGaussian2 g;
  g.mean << 1.0, -2.0;
  g.sqrt_cov = randomFactor(rng);
  for (const auto& abk :
       {Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(1e-3, 2.0, 0.0), Eigen::Vector3d(0.5, 2.0, 3.0)}) {
    const UnscentedWeights w = UnscentedWeights::make(abk(0), abk(1), abk(2));
    Eigen::Vector2d mean;
    Eigen::Matrix2d cov;
    unscentedTransform(
        g, w, [](const Eigen::Vector2d& x) { return x; }, mean, cov);
    EXPECT_LT((mean - g.mean).norm(), 1e-9);
    // The central point's extra covariance weight (1 - alpha^2 + beta) multiplies a zero deviation.
    EXPECT_LT((cov - g.covariance()).norm(), 1e-9);
  }
}

TEST(SqrtUkf, UnscentedTransformIsExactForQuadratics) {
  // E[x^T A x + b^T x] = tr(A P) + m^T A m + b^T m for any sigma-point scaling; with
  // n + kappa = 3 the sigma points also carry the Gaussian's fourth moment along each axis,
  // so Var[x1^2] = 4 m1^2 s1^2 + 2 s1^4 is exact too (diagonal P: axis-aligned sigma points).
  SqrtGaussian2 g;
  g.mean << 0.7, -1.3;
  g.sqrt_cov << 0.4, 0.0, 0.0, 0.9;
  const Eigen::Matrix2d p = g.covariance();
  Eigen::Matrix2d a;
  a << 1.5, 0.4, 0.4, -0.7;
  const Eigen::Vector2d b(0.2, 0.5);
  const auto f = [&](const Eigen::Vector2d& x) { return Eigen::Vector2d(x.dot(a * x) + b.dot(x), x(0) * x(0)); };
  Eigen::Vector2d mean;
  Eigen::Matrix2d cov;
  unscentedTransform(g, UnscentedWeights::make(1.0, 0.0, 1.0), f, mean, cov);
  EXPECT_NEAR(mean(0), (a * p).trace() + g.mean.dot(a * g.mean) + b.dot(g.mean), 1e-12);
  const double m1 = g.mean(0), s1 = 0.4;
  EXPECT_NEAR(mean(1), m1 * m1 + s1 * s1, 1e-12);
  EXPECT_NEAR(cov(1, 1), 4 * m1 * m1 * s1 * s1 + 2 * std::pow(s1, 4), 1e-12);
}

TEST(SqrtUkf, UnscentedTransformMatchesPolarToCartesianMoments) {
  // x = (r, theta), r ~ N(rb, sr^2), theta ~ N(tb, st^2) independent, y = r (cos, sin).
  // Closed form: E[cos t] = cos tb e^{-st^2/2}, E[cos^2 t] = (1 + cos 2tb e^{-2 st^2}) / 2, ...
  const double rb = 2.0, sr = 0.2, tb = 0.6, st = 0.3;
  SqrtGaussian2 g;
  g.mean << rb, tb;
  g.sqrt_cov << sr, 0.0, 0.0, st;
  const double e1 = std::exp(-st * st / 2), e2 = std::exp(-2 * st * st), r2 = rb * rb + sr * sr;
  const Eigen::Vector2d mean_true = rb * e1 * Eigen::Vector2d(std::cos(tb), std::sin(tb));
  Eigen::Matrix2d cov_true;
  cov_true(0, 0) = r2 * 0.5 * (1 + std::cos(2 * tb) * e2) - mean_true(0) * mean_true(0);
  cov_true(1, 1) = r2 * 0.5 * (1 - std::cos(2 * tb) * e2) - mean_true(1) * mean_true(1);
  cov_true(0, 1) = cov_true(1, 0) = r2 * 0.5 * std::sin(2 * tb) * e2 - mean_true(0) * mean_true(1);

  Eigen::Vector2d mean;
  Eigen::Matrix2d cov;
  unscentedTransform(
      g, UnscentedWeights::make(1.0, 0.0, 1.0),
      [](const Eigen::Vector2d& x) { return Eigen::Vector2d(x(0) * std::cos(x(1)), x(0) * std::sin(x(1))); }, mean,
      cov);
  // The UT mean carries e^{-st^2/2} to fourth order in st: the error is rb st^6 / 120 ~ 1.2e-5.
  EXPECT_LT((mean - mean_true).norm(), 2.0 * rb * std::pow(st, 6) / 120.0);
  // Linearisation misses the bias rb (1 - e^{-st^2/2}) ~ 0.088 entirely: the UT is far closer.
  const Eigen::Vector2d mean_linear = rb * Eigen::Vector2d(std::cos(tb), std::sin(tb));
  EXPECT_GT((mean_linear - mean_true).norm(), 1000.0 * (mean - mean_true).norm());
  // The covariance is right to second order only (the UT misses fourth-order cross terms of
  // the cos/sin series): 1.7% off here, where linearisation (J P J^T) is 8.8% off.
  Eigen::Matrix2d jac;
  jac << std::cos(tb), -rb * std::sin(tb), std::sin(tb), rb * std::cos(tb);
  const Eigen::Matrix2d cov_linear = jac * g.covariance() * jac.transpose();
  EXPECT_LT((cov - cov_true).norm(), 0.02 * cov_true.norm());
  EXPECT_LT((cov - cov_true).norm(), 0.25 * (cov_linear - cov_true).norm());
}

TEST(SqrtUkf, LinearMeasurementUpdateEqualsKalman) {
  // With a linear h the unscented transform is exact, so the square-root UKF update is the
  // Kalman update (values stay far below pi, so the angular wrapping is the identity).
  std::mt19937 rng(4);
  const Eigen::Vector2d a(0.3, -0.2);
  for (int k = 0; k < 20; ++k) {
    SqrtGaussian2 g;
    g.mean << 0.5 * k / 20.0, -0.3;
    g.sqrt_cov = randomFactor(rng);
    const double z = 0.25, r = 0.01;
    const Eigen::Matrix2d p = g.covariance();
    const double s = a.dot(p * a) + r;
    const Eigen::Vector2d gain = p * a / s;
    const Eigen::Vector2d mean_kf = g.mean + gain * (z - linearMeasurement(g.mean));
    const Eigen::Matrix2d p_kf = p - gain * s * gain.transpose();

    const ScalarUpdate u = sqrtUkfUpdate(g, UnscentedWeights::make(1.0, 0.0, 1.0), linearMeasurement, z, r);
    ASSERT_TRUE(u.ok);
    EXPECT_NEAR(u.innovation_var, s, 1e-12);
    EXPECT_LT((g.mean - mean_kf).norm(), 1e-12);
    EXPECT_LT((g.covariance() - p_kf).norm(), 1e-12);
  }
}

TEST(SqrtUkf, BearingInnovationIsWrapped) {
  // A source just behind on the left (theta ~ +179 deg) measured just behind on the right
  // (theta = -179 deg): the innovation is +2 deg (counter-clockwise across the seam), not -358 deg.
  SqrtGaussian2 g;
  g.mean << -2.0 * std::cos(0.0175), 2.0 * std::sin(0.0175);
  g.sqrt_cov = 0.05 * Eigen::Matrix2d::Identity();
  const double z = -3.14159265358979 + 0.0175;
  const ScalarUpdate u = sqrtUkfUpdate(g, UnscentedWeights::make(1.0, 0.0, 1.0), bearing, z, 1e-4);
  ASSERT_TRUE(u.ok);
  EXPECT_NEAR(u.innovation, 2 * 0.0175, 2e-3);
  // Prior bearing std 0.025 rad, measurement 0.01 rad: the mean moves ~86% of the way, across
  // the +-pi seam.
  const double theta = std::atan2(g.mean.y(), g.mean.x());
  EXPECT_LT(theta, 0.0);
  EXPECT_NEAR(theta, z, 1e-2);
}

TEST(SqrtUkf, CholUpdateRefusesSingularFactorsAndNonFiniteNumbers) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Eigen::Matrix2d singular = Eigen::Matrix2d::Identity();
  singular(1, 1) = 0.0;
  Eigen::Matrix2d l = singular;
  EXPECT_FALSE(cholUpdate(l, Eigen::Vector2d(0.3, 0.4), 1.0));
  l = Eigen::Matrix2d::Identity();
  EXPECT_FALSE(cholUpdate(l, Eigen::Vector2d(nan, 0.0), 1.0));
  l = Eigen::Matrix2d::Identity();
  EXPECT_FALSE(cholUpdate(l, Eigen::Vector2d(0.0, inf), 1.0));
  l = Eigen::Matrix2d::Identity();
  l(1, 0) = nan;
  EXPECT_FALSE(cholUpdate(l, Eigen::Vector2d(0.1, 0.1), 1.0));
}

TEST(SqrtUkf, UsableMeansFiniteTriangularPositiveAndInDoubleRange) {
  SqrtGaussian2 g;
  g.mean << 1.0, 2.0;
  g.sqrt_cov << 0.5, 0.0, 0.1, 0.3;
  EXPECT_TRUE(isUsable(g));
  SqrtGaussian2 b = g;
  b.mean.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isUsable(b));
  b = g;
  b.sqrt_cov(1, 1) = 0.0;  // singular
  EXPECT_FALSE(isUsable(b));
  b = g;
  b.sqrt_cov(0, 0) = -0.5;  // the factor's diagonal is positive by convention
  EXPECT_FALSE(isUsable(b));
  b = g;
  b.sqrt_cov(0, 1) = 0.2;  // not lower-triangular
  EXPECT_FALSE(isUsable(b));
  b = g;
  b.sqrt_cov = 1e-80 * Eigen::Matrix2d::Identity();  // det P = 1e-320: denormal
  EXPECT_FALSE(isUsable(b));
  b.sqrt_cov = 1e-70 * Eigen::Matrix2d::Identity();  // det P = 1e-280: fine
  EXPECT_TRUE(isUsable(b));
  b.sqrt_cov = 1e155 * Eigen::Matrix2d::Identity();  // P = 1e310: overflows
  EXPECT_FALSE(isUsable(b));
}

TEST(SqrtUkf, AnUndefinedInnovationLeavesTheGaussianUntouched) {
  const UnscentedWeights w = UnscentedWeights::make(1.0, 0.0, 1.0);
  SqrtGaussian2 g;
  g.mean << 2.0, 1.0;
  g.sqrt_cov << 0.3, 0.0, 0.1, 0.2;
  const SqrtGaussian2 before = g;
  for (const auto& zr : {std::make_pair(std::nan(""), 1e-3), std::make_pair(0.4, std::nan("")),
                         std::make_pair(0.4, std::numeric_limits<double>::infinity())}) {
    const ScalarUpdate u = sqrtUkfUpdate(g, w, bearing, zr.first, zr.second);
    EXPECT_FALSE(u.innovation_ok);
    EXPECT_FALSE(u.ok);
    EXPECT_EQ(g.mean, before.mean);
    EXPECT_EQ(g.sqrt_cov, before.sqrt_cov);
  }
  const ScalarUpdate u = sqrtUkfUpdate(g, w, bearing, 0.4, 1e-3);
  EXPECT_TRUE(u.innovation_ok && u.ok);
}
