// F(u), the predicted ITD variance after a head motion: its AutoDiff gradient against finite
// differences, and its value and gradient against the linearised closed form far from the head.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "binloc/rt/angles.h"
#include "binloc/control/predicted_variance.h"

using namespace binloc;

namespace {

const UnscentedWeights kWeights = UnscentedWeights::make(1.0, 0.0, 1.0);
constexpr double kR = 30e-6 * 30e-6;

Gaussian2 isotropic(double azimuth, double range, double sigma) {
  Gaussian2 g;
  g.mean = range * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
  g.cov = sigma * sigma * Eigen::Matrix2d::Identity();
  return g;
}

// The model without its two-path term, whose far field is Woodworth's
// g(theta) = k a/c (theta + sin theta) for |theta| < pi/2, with the default frequency factor.
ItdModelParams shortestPath() {
  ItdModelParams p;
  p.two_path_length = 0.0;
  return p;
}
struct FarField {
  double k = ItdModelParams{}.frequency_factor * ItdModelParams{}.head_radius / ItdModelParams{}.speed_of_sound;
  double d1(double th) const { return k * (1 + std::cos(th)); }
  double d2(double th) const { return -k * std::sin(th); }
};

}  // namespace

TEST(PredictedItdVariance, AutoDiffGradientMatchesFiniteDifferences) {
  const ItdModel model;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> az(-kPi, kPi), range(0.6, 4.0), sd(0.05, 0.8), corr(-0.8, 0.8);
  for (int trial = 0; trial < 40; ++trial) {
    Gaussian2 g = isotropic(az(rng), range(rng), 1.0);
    const double sx = sd(rng), sy = sd(rng), c = corr(rng);
    g.cov << sx * sx, c * sx * sy, c * sx * sy, sy * sy;
    const PredictedItdVariance f(model, g, kR, kWeights);
    const Eigen::Vector3d grad = f.gradientAtZero();
    for (int i = 0; i < 3; ++i) {
      const double h = 1e-6;
      Eigen::Vector3d up = Eigen::Vector3d::Zero(), down = up;
      up(i) = h;
      down(i) = -h;
      const double fd = (f.value(up) - f.value(down)) / (2 * h);
      EXPECT_NEAR(grad(i), fd, 1e-5 * std::abs(fd) + 1e-4 * grad.norm()) << "trial " << trial << " axis " << i;
    }
  }
}

TEST(PredictedItdVariance, RotationFollowsTheItdSlope) {
  // Small isotropic uncertainty far away: F(0, 0, phi) - R = (sigma / r)^2 g'(theta0 - phi)^2.
  // On the boresight any turn lowers F (the auditory fovea is ahead); with the source on the
  // interaural axis, turning towards it raises F by the predicted amount.
  const ItdModel model(shortestPath());
  const FarField ff;
  const double r = 50.0, sigma = 0.1;
  for (double theta0 : {0.0, kPi / 2 - 0.2}) {
    const PredictedItdVariance f(model, isotropic(theta0, r, sigma), kR, kWeights);
    for (double phi : {-0.6, -0.3, -0.15, 0.0, 0.3, 0.6}) {
      if (std::abs(theta0 - phi) > kPi / 2 - 0.02) continue;  // the formula holds in front only
      const double expected = std::pow(sigma / r * ff.d1(theta0 - phi), 2);
      EXPECT_NEAR(f.value({0, 0, phi}) - kR, expected, 0.01 * expected) << theta0 << " " << phi;
    }
  }
  const PredictedItdVariance ahead(model, isotropic(0.0, r, sigma), kR, kWeights);
  EXPECT_NEAR(ahead.gradientAtZero()(2), 0.0, 1e-18);
  const PredictedItdVariance left(model, isotropic(kPi / 2 - 0.2, r, sigma), kR, kWeights);
  EXPECT_GT(left.value({0, 0, 0.3}), left.value({0, 0, 0}));  // turning towards it helps
}

TEST(PredictedItdVariance, GradientMatchesTheLinearisedClosedForm) {
  // F - R = sigma^2 g'(theta)^2 / r^2 with theta, r the source's bearing and range after the
  // motion. So: dF/d(towards) = 2 sigma^2 g'^2 / r^3 > 0 (approach the source);
  // dF/d(perpendicular, CCW) = -2 sigma^2 g' g'' / r^3 (bearing changes by -dT / r);
  // dF/dphi = -2 sigma^2 g' g'' / r^2.
  const ItdModel model(shortestPath());
  const FarField ff;
  const double r = 50.0, sigma = 0.1, th = deg2rad(30.0);
  const PredictedItdVariance f(model, isotropic(th, r, sigma), kR, kWeights);
  const Eigen::Vector3d grad = f.gradientAtZero();
  const Eigen::Vector2d towards(std::cos(th), std::sin(th)), perp(-std::sin(th), std::cos(th));
  const double s2 = sigma * sigma;
  const double d_towards = 2 * s2 * std::pow(ff.d1(th), 2) / std::pow(r, 3);
  const double d_perp = -2 * s2 * ff.d1(th) * ff.d2(th) / std::pow(r, 3);
  const double d_phi = -2 * s2 * ff.d1(th) * ff.d2(th) / (r * r);
  EXPECT_NEAR(grad.head<2>().dot(towards), d_towards, 0.02 * d_towards);
  EXPECT_NEAR(grad.head<2>().dot(perp), d_perp, 0.02 * std::abs(d_perp));
  EXPECT_NEAR(grad(2), d_phi, 0.01 * std::abs(d_phi));
  EXPECT_GT(d_perp, 0.0);  // passing the source towards its side of the head: bearing to the fovea
}

TEST(PredictedItdVariance, TranslationRevealsRangeUncertainty) {
  // Ahead, uncertain only in range: every sigma point has ITD ~ 0, F ~ R. A sideways step puts
  // the near and far points at different bearings; F grows with the step, either way. Far from
  // the head (20 m, so the far-field formula holds) the UT value is computable by hand: sigma
  // points at ranges r_i = 20 (the centre and the two lateral points: weight 1/3 + 2/6),
  // 20 -+ sqrt(3) 5 (1/6 each) sit at bearings
  // atan2(-T, r_i) after the step, with ITDs k a/c (theta + sin theta).
  const ItdModel model(shortestPath());
  Gaussian2 g;
  g.mean = {20.0, 0.0};
  g.cov << 5.0 * 5.0, 0, 0, 1e-6;
  const PredictedItdVariance f(model, g, kR, kWeights);
  const double at_rest = f.value({0, 0, 0}) - kR;
  EXPECT_LT(at_rest, 1e-6 * kR);
  const FarField ff;
  for (double step : {1.0, 2.0}) {
    const double ranges[3] = {20.0, 20.0 - std::sqrt(3.0) * 5.0, 20.0 + std::sqrt(3.0) * 5.0};
    const double w[3] = {2.0 / 3, 1.0 / 6, 1.0 / 6};
    double z[3], mean = 0.0, var = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double th = std::atan2(-step, ranges[i]);
      z[i] = ff.k * (th + std::sin(th));
      mean += w[i] * z[i];
    }
    for (int i = 0; i < 3; ++i) var += w[i] * (z[i] - mean) * (z[i] - mean);
    EXPECT_NEAR(f.value({0, step, 0}) - kR, var, 0.02 * var) << step;
    EXPECT_NEAR(f.value({0, step, 0}), f.value({0, -step, 0}), 1e-9 * kR);
    EXPECT_GT(f.value({0, step, 0}) - kR, 1e3 * at_rest);
  }
}

TEST(PredictedItdVariance, RejectsASingularBelief) {
  Gaussian2 g;
  g.cov.setZero();
  EXPECT_THROW(PredictedItdVariance(ItdModel(), g, kR, kWeights), std::invalid_argument);
}
