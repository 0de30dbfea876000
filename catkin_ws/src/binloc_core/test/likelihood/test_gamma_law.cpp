#include <cmath>

#include <gtest/gtest.h>

#include "binloc/likelihood/gamma_law.h"

namespace binloc {
namespace {

// Reference values: chi-square upper quantiles from standard tables (chi2(2a)/2 = Gamma(a, 1)).
TEST(GammaLaw, QuantilesMatchChiSquareTables) {
  EXPECT_NEAR(2.0 * gammaUpperQuantile(0.5, 0.05), 3.841459, 1e-5);               // 1 dof
  EXPECT_NEAR(2.0 * gammaUpperQuantile(5.0, 1e-3), 29.58830, 1e-4);               // 10 dof
  EXPECT_NEAR(2.0 * gammaUpperQuantile(50.0, 1e-3), 149.4493, 1e-3);              // 100 dof
  EXPECT_NEAR(2.0 * gammaUpperQuantile(1.0, 0.01), -2.0 * std::log(0.01), 1e-9);  // exponential
}

TEST(GammaLaw, TailAndQuantileAreInverse) {
  for (double a : {0.7, 3.0, 69.0, 400.0})
    for (double p : {0.5, 1e-2, 1e-3, 1e-6}) EXPECT_NEAR(gammaUpperTail(a, gammaUpperQuantile(a, p)) / p, 1.0, 1e-8);
  // Gamma(1, 1) is the unit exponential: Q(1, x) = exp(-x).
  EXPECT_NEAR(gammaUpperTail(1.0, 2.5), std::exp(-2.5), 1e-14);
}

}  // namespace
}  // namespace binloc
