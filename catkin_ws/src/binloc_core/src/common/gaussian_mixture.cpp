#include "binloc/common/gaussian_mixture.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "binloc/rt/angles.h"

namespace binloc {

Gaussian2 momentMatch(const Mixture& mixture) {
  double total = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& h : mixture) {
    total += h.weight;
    mean += h.weight * h.gaussian.mean;
  }
  if (!(total > 0.0)) throw std::invalid_argument("momentMatch: mixture has no positive weight");
  mean /= total;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& h : mixture) {
    const Eigen::Vector2d d = h.gaussian.mean - mean;
    cov += (h.weight / total) * (h.gaussian.cov + d * d.transpose());
  }
  return {mean, cov};
}

double entropy(const Eigen::Matrix2d& cov) { return 1.0 + std::log(2.0 * kPi) + 0.5 * std::log(cov.determinant()); }

int mostProbable(const Mixture& mixture) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(mixture.size()); ++i)
    if (best < 0 || mixture[i].weight > mixture[best].weight) best = i;
  return best;
}

double normaliseWeights(Mixture& mixture) {
  double total = 0.0;
  for (const auto& h : mixture) total += h.weight;
  if (total > 0.0)
    for (auto& h : mixture) h.weight /= total;
  return total;
}

double mahalanobis2(const Gaussian2& g, const Eigen::Vector2d& x) {
  const Eigen::Vector2d d = x - g.mean;
  return d.dot(g.cov.ldlt().solve(d));
}

}  // namespace binloc
