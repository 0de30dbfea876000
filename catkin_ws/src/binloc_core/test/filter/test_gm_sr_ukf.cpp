// GmSrUkf against the Kalman filter (linear-Gaussian case), and its mixture bookkeeping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "binloc/rt/angles.h"
#include "binloc/filter/gm_sr_ukf.h"

#include "mixture_builders.h"

using namespace binloc;
using binloc::test::hypothesis;

namespace {

// A linear measurement: the unscented transform is then exact, so the GmSrUkf must equal the
// Kalman filter. Its values stay within +-0.6 rad here, so the azimuth wrapping never acts.
const Eigen::Vector2d kA(0.12, -0.08);
double linearMeasurement(const Eigen::Vector2d& s) { return kA.dot(s); }

struct Kalman {
  Eigen::Vector2d m;
  Eigen::Matrix2d p;
};

// The filter's process model written out with explicit covariances.
void kalmanPredict(Kalman& k, const Pose2& motion, double dt, const FilterParams& fp) {
  const Eigen::Matrix2d f = motion.rotation().transpose();
  k.m = f * (k.m - motion.translation());
  const double var_t = fp.odometry_translation_variance * motion.translation().norm() + fp.source_motion_density * dt;
  const Eigen::Vector2d tangent(k.m.y(), -k.m.x());
  k.p = f * k.p * f.transpose() + var_t * Eigen::Matrix2d::Identity() +
        fp.odometry_rotation_variance * std::abs(motion.yaw) * tangent * tangent.transpose();
}

double kalmanUpdate(Kalman& k, double z, double r) {  // returns the predictive density of z
  const double s = kA.dot(k.p * kA) + r;
  const Eigen::Vector2d gain = k.p * kA / s;
  const double nu = z - kA.dot(k.m);
  k.m += gain * nu;
  k.p -= gain * s * gain.transpose();
  return std::exp(-0.5 * nu * nu / s) / std::sqrt(2.0 * kPi * s);
}

FilterParams linearParams() {
  FilterParams p;
  p.odometry_translation_variance = 1e-3;
  p.odometry_rotation_variance = 2e-3;
  p.source_motion_density = 1e-3;
  p.prune_weight = 0.0;
  p.merge_distance = 0.0;
  p.max_hypotheses = 16;
  return p;
}

}  // namespace

TEST(GmSrUkf, LinearGaussianEqualsKalmanFilter) {
  const FilterParams fp = linearParams();
  GmSrUkf filter(fp, linearMeasurement);
  filter.initialise({hypothesis(1.0, 2.0, 1.0, 0.5, 0.1, 0.3)});
  Kalman kf{filter.hypotheses()[0].gaussian.mean, filter.hypotheses()[0].gaussian.cov};

  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  for (int k = 0; k < 200; ++k) {
    const Pose2 motion{0.02 * n01(rng), 0.02 * n01(rng), 0.03 * n01(rng)};
    filter.predict(motion, 0.05);
    kalmanPredict(kf, motion, 0.05, fp);
    LikelihoodMixture lik;
    const double z = kA.dot(kf.m) + 0.02 * n01(rng), sigma = 0.03;
    lik.add({z, sigma, 1.0});
    filter.update(lik);
    kalmanUpdate(kf, z, sigma * sigma);
    ASSERT_EQ(filter.hypotheses().size(), 1u);
    ASSERT_LT((filter.hypotheses()[0].gaussian.mean - kf.m).norm(), 1e-9) << "step " << k;
    ASSERT_LT((filter.hypotheses()[0].gaussian.cov - kf.p).norm(), 1e-9) << "step " << k;
  }
}

TEST(GmSrUkf, GaussianSumWeightsArePriorTimesPredictedLikelihood) {
  // Two hypotheses x two components, no pruning or merging: four Kalman pairs whose weights
  // are w_i c_j N(z_j; a^T m_i, a^T P_i a + sigma_j^2), normalised.
  const FilterParams fp = linearParams();
  GmSrUkf filter(fp, linearMeasurement);
  const Mixture prior{hypothesis(0.7, 2.0, 1.0, 0.5, 0.1, 0.3), hypothesis(0.3, -1.0, 2.0, 0.2, -0.05, 0.4)};
  filter.initialise(prior);
  LikelihoodMixture lik;
  lik.add({0.15, 0.05, 0.6});
  lik.add({-0.2, 0.08, 0.4});
  filter.update(lik);

  std::vector<std::pair<double, Kalman>> expected;
  double total = 0.0;
  for (const Hypothesis& h : prior)
    for (const LikelihoodComponent& c : lik) {
      Kalman k{h.gaussian.mean, h.gaussian.cov};
      const double w = h.weight * c.weight * kalmanUpdate(k, c.mean, c.sigma * c.sigma);
      expected.push_back({w, k});
      total += w;
    }
  std::sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const Mixture& post = filter.hypotheses();
  ASSERT_EQ(post.size(), 4u);
  double evidence = 0.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(post[i].weight, expected[i].first / total, 1e-12);
    EXPECT_LT((post[i].gaussian.mean - expected[i].second.m).norm(), 1e-12);
    EXPECT_LT((post[i].gaussian.cov - expected[i].second.p).norm(), 1e-12);
    evidence += expected[i].first;
  }
  EXPECT_NEAR(filter.lastLogEvidence(), std::log(evidence), 1e-12);
}

TEST(GmSrUkf, SelfInitialisesAlongEachBearing) {
  FilterParams fp;
  fp.range_count = 5;
  GmSrUkf filter(fp);
  EXPECT_FALSE(filter.initialised());
  filter.predict(Pose2{0.1, 0.0, 0.1}, 0.05);  // nothing to predict yet
  EXPECT_FALSE(filter.initialised());
  EXPECT_TRUE(std::isnan(filter.entropy()));
  EXPECT_EQ(filter.mostProbable(), -1);

  LikelihoodMixture lik;
  lik.add({deg2rad(40.0), deg2rad(3.0), 0.75});
  lik.add({deg2rad(140.0), deg2rad(3.0), 0.25});
  filter.update(lik);
  ASSERT_TRUE(filter.initialised());
  const Mixture& m = filter.hypotheses();
  ASSERT_EQ(m.size(), 10u);
  const double ratio = std::pow(10.0, 1.0 / 4.0);  // 0.5 .. 5 m in 5 log steps
  for (int j = 0; j < 2; ++j)
    for (int k = 0; k < 5; ++k) {
      const Hypothesis& h = m[j * 5 + k];
      const double r = 0.5 * std::pow(ratio, k), theta = lik.components[j].mean;
      EXPECT_NEAR(h.weight, lik.components[j].weight / 5.0, 1e-12);
      EXPECT_NEAR((h.gaussian.mean - r * Eigen::Vector2d(std::cos(theta), std::sin(theta))).norm(), 0.0, 1e-12);
      // Radial and tangential standard deviations, in the bearing's own axes.
      const Eigen::Vector2d radial(std::cos(theta), std::sin(theta)), tangent(-radial.y(), radial.x());
      EXPECT_NEAR(std::sqrt(radial.dot(h.gaussian.cov * radial)), 0.5 * 0.5 * (ratio - 1.0 / ratio) * r, 1e-12);
      EXPECT_NEAR(std::sqrt(tangent.dot(h.gaussian.cov * tangent)), r * deg2rad(3.0), 1e-12);
      EXPECT_NEAR(radial.dot(h.gaussian.cov * tangent), 0.0, 1e-12);
    }
  EXPECT_EQ(filter.lastLogEvidence(), 0.0);
  filter.reset();
  EXPECT_FALSE(filter.initialised());
}

TEST(GmSrUkf, PredictMovesTheMixtureRigidly) {
  FilterParams fp;
  fp.odometry_translation_variance = 0.0;
  fp.odometry_rotation_variance = 0.0;
  GmSrUkf filter(fp);
  const Mixture prior{hypothesis(1.0, 2.0, 1.0, 0.5, 0.1, 0.3)};
  filter.initialise(prior);
  const Pose2 motion{0.3, -0.2, 0.4};
  filter.predict(motion, 0.05);
  const Eigen::Matrix2d f = motion.rotation().transpose();
  EXPECT_LT((filter.hypotheses()[0].gaussian.mean - applyHeadMotion(motion, prior[0].gaussian.mean)).norm(), 1e-12);
  EXPECT_LT((filter.hypotheses()[0].gaussian.cov - f * prior[0].gaussian.cov * f.transpose()).norm(), 1e-12);
  // The square root stays lower-triangular with a positive diagonal.
  const Eigen::Matrix2d& l = filter.sqrtHypothesis(0).sqrt_cov;
  EXPECT_EQ(l(0, 1), 0.0);
  EXPECT_GT(l(0, 0), 0.0);
  EXPECT_GT(l(1, 1), 0.0);
}

TEST(GmSrUkf, MergesCloseHypothesesByMomentMatching) {
  // A component so wide that the update barely moves anything: the two close hypotheses merge
  // into their moment-matched Gaussian; the far one stays.
  FilterParams fp = linearParams();
  fp.merge_distance = 1.0;
  GmSrUkf filter(fp, linearMeasurement);
  const Mixture prior{hypothesis(0.5, 2.0, 1.0, 0.5, 0.1, 0.3), hypothesis(0.3, 2.2, 1.1, 0.4, 0.0, 0.4),
                      hypothesis(0.2, -3.0, -2.0, 0.1, 0.0, 0.1)};
  filter.initialise(prior);
  // Reference: the same update without merging, then moment matching of the first two by hand.
  FilterParams no_merge = fp;
  no_merge.merge_distance = 0.0;
  GmSrUkf reference(no_merge, linearMeasurement);
  reference.initialise(prior);
  LikelihoodMixture lik;
  lik.add({0.1, 1.0, 1.0});
  filter.update(lik);
  reference.update(lik);
  ASSERT_EQ(reference.hypotheses().size(), 3u);
  ASSERT_EQ(filter.hypotheses().size(), 2u);
  const Mixture close{reference.hypotheses()[0], reference.hypotheses()[1]};
  const Gaussian2 mm = momentMatch(close);
  const Hypothesis& merged = filter.hypotheses()[0];
  EXPECT_NEAR(merged.weight, close[0].weight + close[1].weight, 1e-12);
  EXPECT_LT((merged.gaussian.mean - mm.mean).norm(), 1e-12);
  EXPECT_LT((merged.gaussian.cov - mm.cov).norm(), 1e-12);
  EXPECT_LT((filter.hypotheses()[1].gaussian.mean - reference.hypotheses()[2].gaussian.mean).norm(), 1e-12);
}

TEST(GmSrUkf, PrunesAndCapsTheMixture) {
  FilterParams fp;
  fp.max_hypotheses = 6;
  fp.range_count = 10;
  fp.merge_distance = 0.0;
  GmSrUkf filter(fp);
  LikelihoodMixture lik;
  lik.add({deg2rad(30.0), deg2rad(3.0), 0.5});
  lik.add({deg2rad(150.0), deg2rad(3.0), 0.5});
  filter.update(lik);  // self-initialisation may exceed the cap: 20 hypotheses
  EXPECT_EQ(filter.hypotheses().size(), 20u);
  filter.update(lik);  // 40 pairs; the (30 deg, 150 deg) cross pairs are pruned, 6 kept
  ASSERT_EQ(filter.hypotheses().size(), 6u);
  double total = 0.0;
  for (const Hypothesis& h : filter.hypotheses()) total += h.weight;
  EXPECT_NEAR(total, 1.0, 1e-12);
  for (std::size_t i = 1; i < filter.hypotheses().size(); ++i)
    EXPECT_GE(filter.hypotheses()[i - 1].weight, filter.hypotheses()[i].weight);
}

TEST(GmSrUkf, EmptyLikelihoodLeavesThePosteriorAlone) {
  GmSrUkf filter(FilterParams{});
  filter.initialise({hypothesis(1.0, 2.0, 1.0, 0.5, 0.1, 0.3)});
  filter.update(LikelihoodMixture{});
  EXPECT_LT((filter.hypotheses()[0].gaussian.mean - Eigen::Vector2d(2.0, 1.0)).norm(), 1e-15);
}

TEST(GmSrUkf, OutputsMomentMatchAndEntropy) {
  GmSrUkf filter(FilterParams{});
  const Mixture prior{hypothesis(0.25, 2.0, 1.0, 0.5, 0.1, 0.3), hypothesis(0.75, -1.0, 1.0, 0.2, 0.0, 0.2)};
  filter.initialise(prior);
  const Gaussian2 g = filter.momentMatched();
  EXPECT_LT((g.mean - momentMatch(prior).mean).norm(), 1e-12);
  EXPECT_NEAR(filter.entropy(), entropy(momentMatch(prior).cov), 1e-12);
  EXPECT_EQ(filter.mostProbable(), 1);
}

TEST(GmSrUkf, RejectsBadParameters) {
  FilterParams fp;
  EXPECT_EQ(fp.validate(), "");
  fp.range_min = 6.0;
  fp.max_hypotheses = 0;
  EXPECT_NE(fp.validate().find("range_min"), std::string::npos);
  EXPECT_NE(fp.validate().find("max_hypotheses"), std::string::npos);
  EXPECT_THROW(GmSrUkf{fp}, std::invalid_argument);
  GmSrUkf ok{FilterParams{}};
  EXPECT_THROW(ok.initialise({hypothesis(1.0, 0.0, 0.0, 1.0, 2.0, 1.0)}), std::invalid_argument);  // not PD
}

namespace {

// The front/back pair of peaks a static source at `deg` gives (the mirror about the ears' axis).
LikelihoodMixture frontBackPair(double deg, double sigma_deg = 3.0) {
  LikelihoodMixture lik;
  lik.add({deg2rad(deg), deg2rad(sigma_deg), 0.5});
  lik.add({frontBackMirror(deg2rad(deg)), deg2rad(sigma_deg), 0.5});
  return lik;
}

// Bearings (deg) of the hypotheses that carry at least `min_weight`.
std::vector<double> heavyBearings(const GmSrUkf& filter, double min_weight) {
  std::vector<double> out;
  for (const Hypothesis& h : filter.hypotheses())
    if (h.weight >= min_weight) out.push_back(rad2deg(std::atan2(h.gaussian.mean.y(), h.gaussian.mean.x())));
  return out;
}

}  // namespace

// A window no hypothesis can explain is not assimilated: the posterior stays where it was
// (a UKF update would drag every hypothesis along its bearing towards the far peak).
TEST(GmSrUkf, AnOutlierWindowIsNotAssimilated) {
  GmSrUkf filter(FilterParams{});
  for (int i = 0; i < 20; ++i) filter.update(frontBackPair(40.0));
  const Gaussian2 before = filter.momentMatched();
  filter.update(frontBackPair(-70.0));  // 110 deg away from either side
  EXPECT_EQ(filter.health().outlier_windows, 1u);
  EXPECT_EQ(filter.health().reinitialisations, 0u);
  EXPECT_NEAR((filter.momentMatched().mean - before.mean).norm(), 0.0, 1e-12);
  filter.update(frontBackPair(40.5));  // consistent again: assimilated, the outlier run is over
  EXPECT_GT((filter.momentMatched().mean - before.mean).norm(), 0.0);
  filter.update(frontBackPair(-70.0));
  filter.update(frontBackPair(-70.0));
  EXPECT_EQ(filter.health().outlier_windows, 3u);
  EXPECT_EQ(filter.health().reinitialisations, 0u);  // two in a row only
}

// The source jumps (the soak's re-placement, where the first windows after a reset still held
// the old source): after reinit_after_outliers windows that no hypothesis explains the filter
// starts over along the new peaks, with both front/back sides, instead of following the far
// peak of one side with the hypotheses of the old direction (which ended on the mirror side).
TEST(GmSrUkf, ASourceThatJumpsStartsTheFilterOver) {
  FilterParams fp;
  GmSrUkf filter(fp);
  for (int i = 0; i < 20; ++i) filter.update(frontBackPair(138.0));
  for (int i = 0; i < fp.reinit_after_outliers; ++i) {
    EXPECT_EQ(filter.health().reinitialisations, 0u) << i;
    filter.update(frontBackPair(-19.0));
  }
  EXPECT_EQ(filter.health().reinitialisations, 1u);
  const std::vector<double> bearings = heavyBearings(filter, 1e-3);
  ASSERT_EQ(bearings.size(), static_cast<size_t>(2 * fp.range_count));
  int front = 0, back = 0;
  for (double b : bearings) {
    front += std::abs(b - (-19.0)) < 1e-9;
    back += std::abs(b - (-161.0)) < 1e-9;
  }
  EXPECT_EQ(front, fp.range_count);
  EXPECT_EQ(back, fp.range_count);
}

TEST(GmSrUkf, RefusesABadOutlierGate) {
  FilterParams fp;
  fp.outlier_gate_sigma = 0.0;
  EXPECT_NE(fp.validate().find("outlier_gate_sigma"), std::string::npos);
  fp = FilterParams{};
  fp.reinit_after_outliers = 0;
  EXPECT_NE(fp.validate().find("reinit_after_outliers"), std::string::npos);
}
