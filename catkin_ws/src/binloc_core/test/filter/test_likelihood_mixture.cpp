// The Gaussian-mixture approximation of a log-likelihood on an azimuth grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "binloc/rt/angles.h"
#include "binloc/filter/likelihood_mixture.h"

using namespace binloc;

namespace {

struct Bump {
  double mean, sigma, weight;
};

// The log of a wrapped mixture of Gaussian bumps, normalised to a maximum of 0, on a grid.
std::vector<double> logMixture(const std::vector<double>& grid, const std::vector<Bump>& bumps) {
  std::vector<double> l;
  for (double t : grid) {
    double p = 0.0;
    for (const Bump& b : bumps)
      for (int k = -1; k <= 1; ++k) {
        const double d = t - b.mean + 2.0 * kPi * k;
        p += b.weight * std::exp(-0.5 * d * d / (b.sigma * b.sigma)) / (std::sqrt(2.0 * kPi) * b.sigma);
      }
    l.push_back(std::log(p));
  }
  const double mx = *std::max_element(l.begin(), l.end());
  for (double& v : l) v -= mx;
  return l;
}

std::vector<double> degreeGrid(int first_deg, int last_deg) {
  std::vector<double> g;
  for (int d = first_deg; d <= last_deg; ++d) g.push_back(deg2rad(d));
  return g;
}

}  // namespace

TEST(LikelihoodMixture, RecoversSeparatedGaussianBumps) {
  // The log of a Gaussian is a parabola, so the three-point fit is exact for well separated
  // bumps (the other bump contributes ~1e-40 here), off-grid means included.
  const auto grid = degreeGrid(-180, 179);
  const std::vector<Bump> bumps{{deg2rad(30.3), deg2rad(4.0), 0.7}, {deg2rad(149.7), deg2rad(6.0), 0.3}};
  LikelihoodMixtureParams p;
  p.min_sigma = 1e-3;
  p.pinna_trust = 1.0;  // the peaks as they are
  const LikelihoodMixture m = approximateLikelihood(grid, logMixture(grid, bumps), p);
  ASSERT_EQ(m.count, 2);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(m.components[j].mean, bumps[j].mean, 1e-9);
    EXPECT_NEAR(m.components[j].sigma, bumps[j].sigma, 1e-9);
    EXPECT_NEAR(m.components[j].weight, bumps[j].weight, 1e-9);
  }
}

TEST(LikelihoodMixture, PeakOnTheSeamOfACircularGrid) {
  const auto grid = degreeGrid(-180, 179);
  LikelihoodMixtureParams p;
  p.pinna_trust = 1.0;
  const LikelihoodMixture m = approximateLikelihood(grid, logMixture(grid, {{deg2rad(179.6), deg2rad(5.0), 1.0}}), p);
  ASSERT_EQ(m.count, 1);
  EXPECT_NEAR(angleDiff(m.components[0].mean, deg2rad(179.6)), 0.0, 1e-9);
  EXPECT_NEAR(m.components[0].sigma, deg2rad(5.0), 1e-9);
}

TEST(LikelihoodMixture, TemperatureWidensAndEqualises) {
  // Dividing log L by T widens each peak by sqrt(T) and, the two widths being equal, raises the
  // ratio of the peaks' masses to the power 1/T.
  const auto grid = degreeGrid(-180, 179);
  const auto l = logMixture(grid, {{deg2rad(-40.0), deg2rad(3.0), 0.8}, {deg2rad(-140.0), deg2rad(3.0), 0.2}});
  LikelihoodMixtureParams p;
  p.min_sigma = 1e-3;
  p.temperature = 4.0;
  p.pinna_trust = 1.0;
  const LikelihoodMixture m = approximateLikelihood(grid, l, p);
  ASSERT_EQ(m.count, 2);
  EXPECT_NEAR(m.components[0].sigma, 2.0 * deg2rad(3.0), 1e-9);
  const double ratio = m.components[1].weight / m.components[0].weight;
  EXPECT_NEAR(ratio, std::pow(0.2 / 0.8, 1.0 / 4.0), 1e-9);
}

TEST(LikelihoodMixture, FloorsCapsAndDropsComponents) {
  const auto grid = degreeGrid(-180, 179);
  const std::vector<Bump> bumps{{deg2rad(0.0), deg2rad(0.5), 0.5},
                                {deg2rad(90.0), deg2rad(5.0), 0.3},
                                {deg2rad(-90.0), deg2rad(5.0), 0.2 - 1e-7},
                                {deg2rad(180.0), deg2rad(5.0), 1e-7}};
  LikelihoodMixtureParams p;
  p.pinna_trust = 1.0;
  p.min_sigma = 1e-3;
  p.max_components = 2;
  const LikelihoodMixture two = approximateLikelihood(grid, logMixture(grid, bumps), p);
  ASSERT_EQ(two.count, 2);
  EXPECT_NEAR(two.components[0].mean, 0.0, deg2rad(0.5));
  EXPECT_NEAR(two.components[0].sigma, deg2rad(0.5), 1e-9);  // a narrow peak keeps its width...
  EXPECT_NEAR(two.components[1].mean, deg2rad(90.0), 1e-6);
  EXPECT_NEAR(two.components[0].weight + two.components[1].weight, 1.0, 1e-12);
  p.min_sigma = deg2rad(2.0);  // ...unless the floor is above it
  EXPECT_DOUBLE_EQ(approximateLikelihood(grid, logMixture(grid, bumps), p).components[0].sigma, p.min_sigma);

  p.max_components = 4;
  p.min_relative_mass = 1e-3;  // the 1e-7 bump at 180 deg is dropped
  const LikelihoodMixture three = approximateLikelihood(grid, logMixture(grid, bumps), p);
  EXPECT_EQ(three.count, 3);
}

TEST(LikelihoodMixture, FrontBackContrastScaledByPinnaTrust) {
  // A strong front peak and a weak back peak 2 deg off its exact mirror (as the KEMAR's are).
  const auto grid = degreeGrid(-180, 179);
  const auto l = logMixture(grid, {{deg2rad(30.3), deg2rad(4.0), 0.9}, {deg2rad(151.7), deg2rad(4.0), 0.1}});
  LikelihoodMixtureParams p;
  p.min_sigma = 1e-3;
  const LikelihoodMixture none = approximateLikelihood(grid, l, p);  // pinna_trust 0: the default
  ASSERT_EQ(none.count, 2);
  EXPECT_NEAR(none.components[0].mean, deg2rad(30.3), 1e-9);
  EXPECT_NEAR(none.components[1].mean, deg2rad(149.7), 1e-9);  // the exact mirror, not the back peak
  EXPECT_NEAR(none.components[1].sigma, none.components[0].sigma, 1e-15);
  EXPECT_NEAR(none.components[0].weight, 0.5, 1e-12);
  EXPECT_NEAR(none.components[1].weight, 0.5, 1e-12);
  p.pinna_trust = 0.5;  // log-mass contrast halved: ratio (0.1 / 0.9)^0.5 = 1/3
  const LikelihoodMixture half = approximateLikelihood(grid, l, p);
  ASSERT_EQ(half.count, 2);
  EXPECT_NEAR(half.components[1].weight / half.components[0].weight, 1.0 / 3.0, 1e-9);
}

TEST(LikelihoodMixture, AddsTheMirrorTheLikelihoodSuppressed) {
  const auto grid = degreeGrid(-180, 179);
  const auto l = logMixture(grid, {{deg2rad(-30.0), deg2rad(4.0), 1.0}});  // no back peak at all
  const LikelihoodMixture m = approximateLikelihood(grid, l, LikelihoodMixtureParams{});
  ASSERT_EQ(m.count, 2);
  EXPECT_NEAR(m.components[1].mean, deg2rad(-150.0), 1e-9);
  EXPECT_NEAR(m.components[1].sigma, m.components[0].sigma, 1e-15);
  EXPECT_NEAR(m.components[1].weight, 0.5, 1e-12);
  // Trusting the pinna, the mirror's mass is the likelihood there: negligible, dropped.
  LikelihoodMixtureParams trust;
  trust.pinna_trust = 0.5;
  EXPECT_EQ(approximateLikelihood(grid, l, trust).count, 1);
}

TEST(LikelihoodMixture, LateralPeakIsItsOwnMirror) {
  const auto grid = degreeGrid(-180, 179);
  const LikelihoodMixture m =
      approximateLikelihood(grid, logMixture(grid, {{deg2rad(86.0), deg2rad(4.0), 1.0}}), LikelihoodMixtureParams{});
  ASSERT_EQ(m.count, 1);  // its mirror, 94 deg, is within mirror_tolerance
  EXPECT_NEAR(m.components[0].weight, 1.0, 1e-12);
}

TEST(LikelihoodMixture, FlatOrMalformedLikelihoodIsNoMeasurement) {
  const auto grid = degreeGrid(-180, 179);
  EXPECT_TRUE(approximateLikelihood(grid, std::vector<double>(grid.size(), 0.0), {}).empty());
  EXPECT_TRUE(approximateLikelihood(grid, std::vector<double>(3, 0.0), {}).empty());
}

TEST(LikelihoodMixture, OpenGridEdgesAreNotPeaks) {
  // A half-circle grid (-90..90 deg) is not circular: a likelihood rising to its edge has no peak.
  const auto grid = degreeGrid(-90, 90);
  std::vector<double> l;
  for (double t : grid) l.push_back(-std::pow(t - deg2rad(120.0), 2));
  EXPECT_TRUE(approximateLikelihood(grid, l, {}).empty());
}

TEST(LikelihoodMixture, ParamsValidation) {
  LikelihoodMixtureParams p;
  EXPECT_EQ(p.validate(), "");
  p.max_components = 0;
  p.temperature = -1.0;
  const std::string e = p.validate();
  EXPECT_NE(e.find("max_components"), std::string::npos);
  EXPECT_NE(e.find("temperature"), std::string::npos);
  EXPECT_EQ(e.find('\n'), std::string::npos);
}
