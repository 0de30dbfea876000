#pragma once
// Builders of hand-written mixtures for the filter tests.
#include "binloc/common/gaussian_mixture.h"

namespace binloc {
namespace test {

/// A weighted 2-D Gaussian with mean (x, y) and covariance [[sxx, sxy], [sxy, syy]].
inline Hypothesis hypothesis(double w, double x, double y, double sxx, double sxy, double syy) {
  Hypothesis h;
  h.weight = w;
  h.gaussian.mean << x, y;
  h.gaussian.cov << sxx, sxy, sxy, syy;
  return h;
}

}  // namespace test
}  // namespace binloc
