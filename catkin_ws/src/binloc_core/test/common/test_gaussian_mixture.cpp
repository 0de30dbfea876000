#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "binloc/rt/angles.h"
#include "binloc/common/gaussian_mixture.h"

using namespace binloc;

TEST(GaussianMixture, MomentMatchAgainstSamples) {
  // Independent check: the moment-matched mean and covariance equal the sample moments of
  // draws from the mixture.
  Mixture m(2);
  m[0].weight = 0.3;
  m[0].gaussian.mean << 1.0, 2.0;
  m[0].gaussian.cov << 0.2, 0.05, 0.05, 0.1;
  m[1].weight = 0.7;
  m[1].gaussian.mean << -1.0, 2.5;
  m[1].gaussian.cov << 0.1, 0.0, 0.0, 0.3;
  const Gaussian2 g = momentMatch(m);

  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u01;
  const int draws = 400000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sum2 = Eigen::Matrix2d::Zero();
  for (int i = 0; i < draws; ++i) {
    const auto& h = u01(rng) < 0.3 ? m[0] : m[1];
    const Eigen::Matrix2d l = h.gaussian.cov.llt().matrixL();
    const Eigen::Vector2d x = h.gaussian.mean + l * Eigen::Vector2d(n01(rng), n01(rng));
    sum += x;
    sum2 += x * x.transpose();
  }
  const Eigen::Vector2d mean = sum / draws;
  const Eigen::Matrix2d cov = sum2 / draws - mean * mean.transpose();
  EXPECT_NEAR((g.mean - mean).norm(), 0.0, 0.01);
  EXPECT_NEAR((g.cov - cov).norm(), 0.0, 0.01);
  EXPECT_NEAR(g.mean.x(), 0.3 * 1.0 + 0.7 * -1.0, 1e-12);
}

TEST(GaussianMixture, EntropyOfIsotropicGaussian) {
  // h = 1 + ln(2 pi) + 0.5 ln det P; for P = s^2 I that is 1 + ln(2 pi) + 2 ln s.
  const double s = 0.25;
  EXPECT_NEAR(entropy(s * s * Eigen::Matrix2d::Identity()), 1.0 + std::log(2 * kPi) + 2 * std::log(s), 1e-12);
}

TEST(GaussianMixture, WeightsAndMostProbable) {
  Mixture m(3);
  m[0].weight = 1.0;
  m[1].weight = 5.0;
  m[2].weight = 2.0;
  EXPECT_EQ(mostProbable(m), 1);
  EXPECT_DOUBLE_EQ(normaliseWeights(m), 8.0);
  EXPECT_DOUBLE_EQ(m[1].weight, 5.0 / 8.0);
  EXPECT_EQ(mostProbable(Mixture{}), -1);
  EXPECT_THROW(momentMatch(Mixture{}), std::invalid_argument);
}

TEST(GaussianMixture, Mahalanobis) {
  Gaussian2 g;
  g.cov << 4.0, 0.0, 0.0, 1.0;
  EXPECT_NEAR(mahalanobis2(g, Eigen::Vector2d(2.0, 1.0)), 2.0, 1e-12);
}
