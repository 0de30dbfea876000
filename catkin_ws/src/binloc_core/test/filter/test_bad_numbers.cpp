// Bad numbers never poison the GmSrUkf (issue 11). Each kind of fault is fed in: it is
// detected, counted by its cause and skipped, the mixture stays finite and normalised, and what
// the filter still does equals what a filter that never saw the fault does.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <ostream>
#include <random>

#include "binloc/rt/angles.h"
#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/filter/likelihood_mixture.h"
#include "scene_runner.h"
#include "mixture_builders.h"

namespace binloc {

// GmSrUkf's fault-injection seam (a friend): corrupts a hypothesis in place, as a numerical
// accident would, behind the checks of initialise().
struct GmSrUkfFaultInjection {
  static SqrtGaussian2& hypothesis(GmSrUkf& f, int i) { return f.tracks_[i].g; }
  static double& logWeight(GmSrUkf& f, int i) { return f.tracks_[i].log_weight; }
};

}  // namespace binloc

using namespace binloc;
using binloc::test::hypothesis;
using Inject = GmSrUkfFaultInjection;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A linear measurement (the unscented transform is exact for it) whose values stay within
// +-1 rad here, so that the filter reduces to Kalman filters and comparisons are exact.
double linearMeasurement(const Eigen::Vector2d& s) { return 0.12 * s.x() - 0.08 * s.y(); }
// The same, undefined in the half plane x > 3 (a measurement model with a hole).
double holedMeasurement(const Eigen::Vector2d& s) { return s.x() > 3.0 ? kNaN : linearMeasurement(s); }

FilterParams exactParams() {  // no pruning, no merging: every pair is kept
  FilterParams p;
  p.prune_weight = 0.0;
  p.merge_distance = 0.0;
  p.max_hypotheses = 16;
  return p;
}

const Mixture kPrior{hypothesis(0.5, 2.0, 1.0, 0.5, 0.1, 0.3), hypothesis(0.3, -1.0, 2.0, 0.2, -0.05, 0.4),
                     hypothesis(0.2, 1.0, -1.5, 0.3, 0.0, 0.2)};

LikelihoodMixture twoComponents() {
  LikelihoodMixture lik;
  lik.add({0.15, 0.05, 0.6});
  lik.add({-0.2, 0.08, 0.4});
  return lik;
}

// Finite weights summing to one, finite means, positive definite covariances, finite entropy.
void expectFiniteAndNormalised(const GmSrUkf& f) {
  ASSERT_TRUE(f.initialised());
  double total = 0.0;
  for (const Hypothesis& h : f.hypotheses()) {
    ASSERT_TRUE(std::isfinite(h.weight) && h.weight >= 0.0);
    ASSERT_TRUE(h.gaussian.mean.allFinite() && h.gaussian.cov.allFinite());
    ASSERT_GT(h.gaussian.cov.determinant(), 0.0);
    total += h.weight;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(f.entropy()));
}

void expectSameMixture(const Mixture& a, const Mixture& b, double tol = 1e-12) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].weight, b[i].weight, tol) << "hypothesis " << i;
    EXPECT_LE((a[i].gaussian.mean - b[i].gaussian.mean).norm(), tol) << "hypothesis " << i;
    EXPECT_LE((a[i].gaussian.cov - b[i].gaussian.cov).norm(), tol) << "hypothesis " << i;
  }
}

void expectOnlyFault(const FilterHealth& h, std::uint64_t FilterHealth::*cause, std::uint64_t count) {
  EXPECT_EQ(h.*cause, count);
  EXPECT_EQ(h.total(), count) << "a fault of another cause was counted";
}

// ---------------------------------------------------------------- corrupted hypotheses

struct Corruption {
  const char* name;
  void (*apply)(GmSrUkf& f, int i);
};

const Corruption kCorruptions[] = {
    {"zero square-root factor", [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).sqrt_cov.setZero(); }},
    {"singular square-root factor", [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).sqrt_cov(1, 1) = 0.0; }},
    {"negative diagonal", [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).sqrt_cov(0, 0) = -0.5; }},
    {"NaN in the factor", [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).sqrt_cov(1, 0) = kNaN; }},
    {"Inf in the factor", [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).sqrt_cov(0, 0) = kInf; }},
    // Finite, but its covariance's determinant underflows (1e-160^4): numerically singular.
    {"underflowing factor",
     [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).sqrt_cov = 1e-160 * Eigen::Matrix2d::Identity(); }},
    // Finite, but its covariance overflows (1e160^2).
    {"overflowing factor", [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).sqrt_cov(1, 1) = 1e160; }},
    {"NaN mean", [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).mean.x() = kNaN; }},
    {"Inf mean", [](GmSrUkf& f, int i) { Inject::hypothesis(f, i).mean.y() = -kInf; }},
    {"NaN weight", [](GmSrUkf& f, int i) { Inject::logWeight(f, i) = kNaN; }},
    {"infinite weight", [](GmSrUkf& f, int i) { Inject::logWeight(f, i) = kInf; }},
};

void PrintTo(const Corruption& c, std::ostream* os) { *os << c.name; }

class CorruptHypothesis : public ::testing::TestWithParam<Corruption> {};

TEST_P(CorruptHypothesis, IsDroppedAtUpdateAndTheOthersUpdateAsIfItNeverExisted) {
  GmSrUkf filter(exactParams(), linearMeasurement), reference(exactParams(), linearMeasurement);
  filter.initialise(kPrior);
  reference.initialise({kPrior[0], kPrior[2]});
  GetParam().apply(filter, 1);
  filter.update(twoComponents());
  reference.update(twoComponents());
  expectOnlyFault(filter.health(), &FilterHealth::dropped_hypotheses, 1);
  expectFiniteAndNormalised(filter);
  expectSameMixture(filter.hypotheses(), reference.hypotheses());
}

TEST_P(CorruptHypothesis, IsDroppedAtPredictAndTheOthersMoveAsIfItNeverExisted) {
  GmSrUkf filter(exactParams(), linearMeasurement), reference(exactParams(), linearMeasurement);
  filter.initialise(kPrior);
  reference.initialise({kPrior[0], kPrior[2]});
  GetParam().apply(filter, 1);
  const Pose2 motion{0.1, -0.05, 0.2};
  filter.predict(motion, 0.05);
  reference.predict(motion, 0.05);
  expectOnlyFault(filter.health(), &FilterHealth::dropped_hypotheses, 1);
  expectFiniteAndNormalised(filter);
  expectSameMixture(filter.hypotheses(), reference.hypotheses());
}

INSTANTIATE_TEST_SUITE_P(Faults, CorruptHypothesis, ::testing::ValuesIn(kCorruptions),
                         [](const ::testing::TestParamInfo<Corruption>& info) {
                           std::string name = info.param.name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(BadNumbers, EveryHypothesisCorruptedResetsAndTheWindowSelfInitialisesAgain) {
  LikelihoodMixture lik;
  lik.add({deg2rad(40.0), deg2rad(3.0), 0.75});
  lik.add({deg2rad(140.0), deg2rad(3.0), 0.25});
  GmSrUkf filter{FilterParams{}}, fresh{FilterParams{}};
  filter.update(lik);
  const int n = static_cast<int>(filter.hypotheses().size());
  ASSERT_EQ(n, 20);
  for (int i = 0; i < n; ++i) Inject::hypothesis(filter, i).sqrt_cov(0, 0) = kNaN;
  filter.update(lik);
  fresh.update(lik);
  EXPECT_EQ(filter.health().dropped_hypotheses, static_cast<std::uint64_t>(n));
  EXPECT_EQ(filter.health().resets, 1u);
  EXPECT_EQ(filter.health().total(), static_cast<std::uint64_t>(n) + 1);
  expectFiniteAndNormalised(filter);
  expectSameMixture(filter.hypotheses(), fresh.hypotheses());
  // predict() on a fully corrupted mixture leaves the filter uninitialised, with a finite output.
  for (int i = 0; i < n; ++i) Inject::hypothesis(filter, i).mean.x() = kInf;
  filter.predict(Pose2{0.1, 0.0, 0.1}, 0.05);
  EXPECT_FALSE(filter.initialised());
  EXPECT_TRUE(filter.hypotheses().empty());
  EXPECT_EQ(filter.health().resets, 2u);
}

// ---------------------------------------------------------------- bad measurements

struct BadComponent {
  const char* name;
  LikelihoodComponent component;
};

const BadComponent kBadComponents[] = {
    {"NaN_azimuth", {kNaN, 0.05, 0.4}},
    {"Inf_azimuth", {kInf, 0.05, 0.4}},
    {"zero_sigma", {-0.2, 0.0, 0.4}},
    {"sigma_whose_square_underflows", {-0.2, 1e-170, 0.4}},
    {"sigma_whose_square_overflows", {-0.2, 1e170, 0.4}},
    {"NaN_sigma", {-0.2, kNaN, 0.4}},
    {"zero_weight", {-0.2, 0.05, 0.0}},
    {"negative_weight", {-0.2, 0.05, -0.4}},
    {"NaN_weight", {-0.2, 0.05, kNaN}},
    {"Inf_weight", {-0.2, 0.05, kInf}},
};

void PrintTo(const BadComponent& c, std::ostream* os) { *os << c.name; }

class BadMeasurement : public ::testing::TestWithParam<BadComponent> {};

TEST_P(BadMeasurement, SkipsItsWholeWindowAndNeverInitialises) {
  // The good component is not used alone either: without the bad one's mass, the mixture would
  // say the source cannot be where the bad one pointed.
  LikelihoodMixture lik;
  lik.add({0.15, 0.05, 0.6});
  lik.add(GetParam().component);
  GmSrUkf filter(exactParams(), linearMeasurement);
  filter.initialise(kPrior);
  const Mixture before = filter.hypotheses();
  filter.update(lik);
  EXPECT_EQ(filter.health().rejected_components, 1u);
  EXPECT_EQ(filter.health().skipped_updates, 1u);
  EXPECT_EQ(filter.health().total(), 2u);
  expectSameMixture(filter.hypotheses(), before, 0.0);
  GmSrUkf fresh{FilterParams{}};
  fresh.update(lik);
  EXPECT_FALSE(fresh.initialised());
  EXPECT_EQ(fresh.health().skipped_updates, 1u);
}

INSTANTIATE_TEST_SUITE_P(Faults, BadMeasurement, ::testing::ValuesIn(kBadComponents),
                         [](const ::testing::TestParamInfo<BadComponent>& info) {
                           return std::string(info.param.name);
                         });

TEST(BadNumbers, NonFiniteHeadMotionIsSkipped) {
  GmSrUkf filter(exactParams(), linearMeasurement);
  filter.initialise(kPrior);
  const Mixture before = filter.hypotheses();
  filter.predict(Pose2{kNaN, 0.0, 0.0}, 0.05);
  filter.predict(Pose2{0.0, 0.1, kInf}, 0.05);
  filter.predict(Pose2{0.1, 0.0, 0.0}, kNaN);
  expectOnlyFault(filter.health(), &FilterHealth::rejected_motions, 3);
  expectSameMixture(filter.hypotheses(), before, 0.0);
}

TEST(BadNumbers, AnUndefinedMeasurementImageLeavesThatHypothesisOut) {
  // Hypothesis 0 lies at x = 5, where the measurement model is undefined: its pairs carry no
  // evidence and drop out; the others update exactly as without it.
  const Mixture prior{hypothesis(0.5, 5.0, 1.0, 0.01, 0.0, 0.01), kPrior[1], kPrior[2]};
  GmSrUkf filter(exactParams(), holedMeasurement), reference(exactParams(), holedMeasurement);
  filter.initialise(prior);
  reference.initialise({kPrior[1], kPrior[2]});
  filter.update(twoComponents());
  reference.update(twoComponents());
  expectOnlyFault(filter.health(), &FilterHealth::failed_innovations, 2);
  expectFiniteAndNormalised(filter);
  expectSameMixture(filter.hypotheses(), reference.hypotheses());
  // When no pair has evidence, the update is skipped and the prior kept.
  GmSrUkf lost(exactParams(), holedMeasurement);
  lost.initialise({prior[0]});
  const Mixture before = lost.hypotheses();
  lost.update(twoComponents());
  EXPECT_EQ(lost.health().failed_innovations, 2u);
  EXPECT_EQ(lost.health().skipped_updates, 1u);
  expectSameMixture(lost.hypotheses(), before, 0.0);
}

double yOnly(const Eigen::Vector2d& s) { return s.y(); }

TEST(BadNumbers, AFailedDowndateKeepsThePriorWeightedByItsPredictedLikelihood) {
  // Hypothesis 1 is nearly singular along y (variance v ~ 1e-150) and the measurement of y is
  // exact to double precision (R = 1e-300 << v eps): the downdate P - K S K^T is zero along y
  // up to rounding, and whether it fails depends on the last bit. Over a sweep of v some fail.
  // A failed one keeps its prior moments; every weight is still w_i N(z; m_iy, v_i + R),
  // normalised, as the Kalman predictive densities say.
  int failed = 0, updated = 0;
  for (int k = 0; k < 200; ++k) {
    const double v = 1e-150 * (1.0 + k / 197.0), r = 1e-300, z = 0.0;
    const Mixture prior{hypothesis(0.5, 1.0, 0.1, 1.0, 0.0, 1.0), hypothesis(0.5, 2.0, 1e-76, 1.0, 0.0, v)};
    GmSrUkf filter(exactParams(), yOnly);
    filter.initialise(prior);
    LikelihoodMixture lik;
    lik.add({z, std::sqrt(r), 1.0});
    filter.update(lik);
    const FilterHealth& h = filter.health();
    ASSERT_LE(h.failed_downdates, 1u);
    ASSERT_EQ(h.total(), h.failed_downdates) << "only downdates may fail here";
    expectFiniteAndNormalised(filter);
    double log_w[2];
    for (int i = 0; i < 2; ++i) {
      const double s = prior[i].gaussian.cov(1, 1) + r, nu = z - prior[i].gaussian.mean.y();
      log_w[i] = -0.5 * (nu * nu / s + std::log(2.0 * kPi * s));
    }
    const Mixture& post = filter.hypotheses();
    ASSERT_EQ(post.size(), 2u);
    const bool first_is_singular = post[0].gaussian.mean.x() > 1.5;
    const Hypothesis& singular = post[first_is_singular ? 0 : 1];
    const Hypothesis& regular = post[first_is_singular ? 1 : 0];
    // The regular one's weight is exp(-172): compared relatively (log-domain weights).
    EXPECT_NEAR(regular.weight / std::exp(log_w[0] - log_w[1]), 1.0, 1e-9);
    if (h.failed_downdates == 1) {
      ++failed;
      EXPECT_EQ(singular.gaussian.mean, prior[1].gaussian.mean);
      EXPECT_LT((singular.gaussian.cov - prior[1].gaussian.cov).norm(), 1e-15);
    } else {
      ++updated;
      EXPECT_NEAR(singular.gaussian.mean.y(), z, 1e-80);  // the exact measurement pulled it to z
    }
  }
  RecordProperty("failed_downdates", failed);
  EXPECT_GT(failed, 0) << "no downdate failed in the sweep: the test exercises nothing";
  EXPECT_GT(updated, 0);
}

TEST(BadNumbers, WeightsFarInTheTailStayFiniteAndNormalised) {
  // Both hypotheses lie ~7000 predicted standard deviations from the measurement: their
  // likelihoods, exp(-2.25e7), underflow to zero in linear arithmetic. The log-domain weights
  // keep their ratio, exp(2). The outlier gate, which would refuse a window that far from
  // every hypothesis, is opened wide: this test is about the weights' arithmetic.
  FilterParams fp = exactParams();
  fp.outlier_gate_sigma = 1e6;
  GmSrUkf filter(fp, yOnly);
  const double z = 3.0, r = 1e-7, s = 1e-7 + r, d = 2.0 * s / z;
  filter.initialise({hypothesis(0.5, 1.0, 0.0, 1e-7, 0.0, 1e-7), hypothesis(0.5, 1.0, d, 1e-7, 0.0, 1e-7)});
  LikelihoodMixture lik;
  lik.add({z, std::sqrt(r), 1.0});
  filter.update(lik);
  EXPECT_EQ(filter.health().total(), 0u);
  expectFiniteAndNormalised(filter);
  const double log_ratio = -0.5 * ((z - d) * (z - d) - z * z) / s;  // log(w_d / w_0), ~2
  ASSERT_EQ(filter.hypotheses().size(), 2u);
  EXPECT_NEAR(filter.hypotheses()[0].weight, 1.0 / (1.0 + std::exp(-log_ratio)), 1e-7);
  EXPECT_NEAR(filter.hypotheses()[0].gaussian.mean.y(), 0.5 * (d + z), 1e-12);  // gain 1/2
}

// ---------------------------------------------------------------- the likelihood grid

TEST(BadNumbers, NonFiniteLikelihoodPointsNeitherFormNorShapeAPeak) {
  // A bump at 40 deg; NaN and +-Inf away from it change nothing but the count of NaN and +Inf
  // (-Inf is a zero likelihood: legitimate); NaN at the peak's neighbour removes that peak (no
  // parabola through it); an all-NaN grid gives nothing.
  std::vector<double> grid, ll;
  for (int d = -180; d < 180; ++d) {
    grid.push_back(deg2rad(d));
    const double a = angleDiff(deg2rad(d), deg2rad(40.3));
    ll.push_back(-0.5 * a * a / (deg2rad(4.0) * deg2rad(4.0)));
  }
  const LikelihoodMixtureParams params;
  const LikelihoodMixture clean = approximateLikelihood(grid, ll, params);
  ASSERT_EQ(clean.count, 2);  // the peak and its front/back mirror
  EXPECT_EQ(clean.invalid_points, 0);

  std::vector<double> bad = ll;
  bad[180 - 90] = kNaN;   // -90 deg
  bad[180 + 100] = kInf;  // 100 deg: +Inf is not a peak either
  bad[180 + 170] = -kInf;
  const LikelihoodMixture far = approximateLikelihood(grid, bad, params);
  EXPECT_EQ(far.invalid_points, 2);
  ASSERT_EQ(far.count, clean.count);
  for (int k = 0; k < far.count; ++k) {
    EXPECT_EQ(far.components[k].mean, clean.components[k].mean);
    EXPECT_EQ(far.components[k].sigma, clean.components[k].sigma);
    EXPECT_EQ(far.components[k].weight, clean.components[k].weight);
  }

  bad = ll;
  bad[180 + 41] = kNaN;  // the peak's right neighbour
  EXPECT_EQ(approximateLikelihood(grid, bad, params).count, 0);

  const std::vector<double> all_nan(grid.size(), kNaN);
  const LikelihoodMixture none = approximateLikelihood(grid, all_nan, params);
  EXPECT_EQ(none.count, 0);
  EXPECT_EQ(none.invalid_points, 360);
  GmSrUkf filter{FilterParams{}};
  filter.update(none);
  EXPECT_EQ(filter.health().invalid_likelihood_points, 360u);
  EXPECT_FALSE(filter.initialised());
}

// ---------------------------------------------------------------- a whole scene

TEST(BadNumbers, AfterFaultsTheLateralSlideStillRecoversTheRange) {
  // The lateral-slide scene of test_synthetic_scenes (range within 10 % for 49 of 50 seeds
  // there), with faults in the first half: a bad likelihood component in every fifth window,
  // non-finite motions while the head is still, the heaviest hypothesis corrupted every seventh
  // step. Every step stays finite, every fault is counted once, and the range is recovered as
  // often as without faults (20 of 20 both; with the bad component's window assimilated
  // without it instead of skipped, 8 of 20).
  const scene::Scene sc{Eigen::Vector2d(1.5, 1.2), scene::lateral(1.2, 0.5, 4.0), 4.5};
  constexpr int kSeeds = 20;
  int within = 0, within_clean = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    FilterHealth injected;
    bool finite_throughout = true;
    const scene::Fault fault = [&](int k, GmSrUkf& filter, Pose2& motion, LikelihoodMixture& lik) {
      if (filter.initialised()) {
        for (const Hypothesis& h : filter.hypotheses())
          finite_throughout = finite_throughout && std::isfinite(h.weight) && h.gaussian.cov.allFinite();
        finite_throughout = finite_throughout && std::isfinite(filter.entropy());
      }
      if (k > 45) return;      // the second half is clean
      if (k == 3 || k == 6) {  // the head is still until t = 0.5 s (k = 10)
        motion.x = kNaN;
        ++injected.rejected_motions;
      }
      if (k % 5 == 0 && !lik.empty()) {  // one component of every fifth window goes bad
        LikelihoodComponent& c = lik.components[0];
        switch ((k / 5) % 3) {
          case 0:
            c.mean = kNaN;
            break;
          case 1:
            c.sigma = 0.0;
            break;
          default:
            c.weight = kInf;
        }
        ++injected.rejected_components;
        ++injected.skipped_updates;
      }
      if (k % 7 == 0 && filter.hypotheses().size() > 1) {  // the heaviest: the worst one to lose
        Inject::hypothesis(filter, filter.mostProbable()).sqrt_cov(1, 0) = kNaN;
        ++injected.dropped_hypotheses;
      }
    };
    std::mt19937 rng(1000 + seed), odometry_rng(5000 + seed);
    const scene::Outcome o = scene::run(sc, FilterParams{}, scene::syntheticMeasure(rng), &odometry_rng, fault);
    std::mt19937 rng_clean(1000 + seed), odometry_clean(5000 + seed);
    const scene::Outcome c = scene::run(sc, FilterParams{}, scene::syntheticMeasure(rng_clean), &odometry_clean);
    ASSERT_TRUE(o.initialised);
    EXPECT_TRUE(finite_throughout) << "seed " << seed;
    EXPECT_EQ(o.health.rejected_motions, injected.rejected_motions) << "seed " << seed;
    EXPECT_EQ(o.health.rejected_components, injected.rejected_components) << "seed " << seed;
    EXPECT_EQ(o.health.skipped_updates, injected.skipped_updates) << "seed " << seed;
    EXPECT_EQ(o.health.dropped_hypotheses, injected.dropped_hypotheses) << "seed " << seed;
    EXPECT_EQ(o.health.total(), injected.total()) << "seed " << seed << ": a fault nobody injected";
    EXPECT_EQ(c.health.total(), 0u);
    within += std::abs(o.best_range - o.true_range) < 0.1 * o.true_range;
    within_clean += std::abs(c.best_range - c.true_range) < 0.1 * c.true_range;
  }
  RecordProperty("within_10_percent", within);
  RecordProperty("within_10_percent_clean", within_clean);
  EXPECT_GE(within, kSeeds - 1);
  EXPECT_GE(within, within_clean - 1);
}

}  // namespace
