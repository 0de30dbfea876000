#include "binloc/filter/sqrt_ukf.h"

#include <cmath>

#include "binloc/rt/angles.h"

namespace binloc {

Eigen::Matrix2d triangularise(const Eigen::Matrix2d& a) {
  // Rotate the columns of A so that its first row becomes (r, 0); A G G^T A^T = A A^T.
  const double r = std::hypot(a(0, 0), a(0, 1));
  Eigen::Matrix2d l = Eigen::Matrix2d::Zero();
  if (r == 0.0) {
    l(1, 1) = std::hypot(a(1, 0), a(1, 1));
    return l;
  }
  const double c = a(0, 0) / r, s = a(0, 1) / r;
  l(0, 0) = r;
  l(1, 0) = a(1, 0) * c + a(1, 1) * s;
  l(1, 1) = std::abs(-a(1, 0) * s + a(1, 1) * c);  // a column's sign does not change L L^T
  return l;
}

bool cholUpdate(Eigen::Matrix2d& l, Eigen::Vector2d v, double sign) {
  // The classic column-by-column rank-one update/downdate of a lower Cholesky factor.
  for (int k = 0; k < 2; ++k) {
    const double d2 = l(k, k) * l(k, k) + sign * v(k) * v(k);
    if (!(d2 > 0.0) || !std::isfinite(d2) || !(l(k, k) > 0.0)) return false;
    const double r = std::sqrt(d2);
    const double c = r / l(k, k), s = v(k) / l(k, k);
    l(k, k) = r;
    for (int i = k + 1; i < 2; ++i) {
      l(i, k) = (l(i, k) + sign * s * v(i)) / c;
      v(i) = c * v(i) - s * l(i, k);
    }
  }
  return l.allFinite();
}

bool isUsable(const SqrtGaussian2& g) {
  const Eigen::Matrix2d& l = g.sqrt_cov;
  if (!g.mean.allFinite() || !l.allFinite() || !(l(0, 0) > 0.0) || !(l(1, 1) > 0.0) || l(0, 1) != 0.0) return false;
  const double det = l(0, 0) * l(1, 1);  // sqrt(det P)
  return std::isnormal(det * det) && g.covariance().allFinite();
}

UnscentedWeights UnscentedWeights::make(double alpha, double beta, double kappa) {
  constexpr double n = 2.0;
  const double lambda = alpha * alpha * (n + kappa) - n;
  UnscentedWeights w;
  w.gamma = std::sqrt(n + lambda);
  w.mean0 = lambda / (n + lambda);
  w.cov0 = w.mean0 + (1.0 - alpha * alpha + beta);
  w.other = 1.0 / (2.0 * (n + lambda));
  return w;
}

Eigen::Matrix<double, 2, 5> sigmaPoints(const SqrtGaussian2& g, const UnscentedWeights& w) {
  Eigen::Matrix<double, 2, 5> x;
  x.col(0) = g.mean;
  for (int i = 0; i < 2; ++i) {
    x.col(1 + i) = g.mean + w.gamma * g.sqrt_cov.col(i);
    x.col(3 + i) = g.mean - w.gamma * g.sqrt_cov.col(i);
  }
  return x;
}

double bearing(const Eigen::Vector2d& state) { return std::atan2(state.y(), state.x()); }

ScalarUpdate sqrtUkfUpdate(SqrtGaussian2& g, const UnscentedWeights& w, MeasurementFunction h, double z, double r_var) {
  const Eigen::Matrix<double, 2, 5> x = sigmaPoints(g, w);
  const double h0 = h(g.mean);
  Eigen::Matrix<double, 1, 5> zs;
  for (int i = 0; i < 5; ++i) zs(i) = h0 + angleDiff(h(Eigen::Vector2d(x.col(i))), h0);

  ScalarUpdate out;
  out.predicted = w.mean0 * zs(0) + w.other * (zs.sum() - zs(0));
  // The innovation "covariance" of a scalar measurement is a 1x1 square root: the outer points
  // (positive weights) and R, then the central point added or removed with its weight's sign.
  double s2 = r_var;
  Eigen::Vector2d pxz = Eigen::Vector2d::Zero();
  for (int i = 1; i < 5; ++i) {
    const double dz = zs(i) - out.predicted;
    s2 += w.other * dz * dz;
    pxz += w.other * (x.col(i) - g.mean) * dz;  // the sigma points' mean is g.mean
  }
  const double dz0 = zs(0) - out.predicted;
  s2 += w.cov0 * dz0 * dz0;
  out.innovation_var = s2;
  out.innovation = angleDiff(z, out.predicted);
  out.innovation_ok = s2 > 0.0 && std::isfinite(s2) && std::isfinite(out.predicted) && std::isfinite(out.innovation);
  if (!out.innovation_ok) return out;

  const Eigen::Vector2d gain = pxz / s2;
  SqrtGaussian2 posterior = g;
  // P+ = P - K S K^T: downdate L by the single column K sqrt(S).
  if (!cholUpdate(posterior.sqrt_cov, gain * std::sqrt(s2), -1.0)) return out;
  posterior.mean += gain * out.innovation;
  if (!isUsable(posterior)) return out;
  g = posterior;
  out.ok = true;
  return out;
}

}  // namespace binloc
