#pragma once
// Square-root unscented Kalman filter primitives for a 2-D state (the source position in the
// head frame). A Gaussian is held by its mean and the lower Cholesky factor L of its
// covariance (P = L L^T); every update works on L directly (Givens rotations and rank-one
// Cholesky updates/downdates), never on P, as in van der Merwe & Wan's square-root UKF.
// Everything here is fixed-size Eigen: no heap allocation.
#include <Eigen/Core>

namespace binloc {

/// A 2-D Gaussian in square-root form.
struct SqrtGaussian2 {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sqrt_cov = Eigen::Matrix2d::Identity();  ///< lower-triangular, positive diagonal

  Eigen::Matrix2d covariance() const { return sqrt_cov * sqrt_cov.transpose(); }
};

/// Lower-triangular L with positive diagonal such that L L^T = A A^T (a Givens rotation of the
/// columns of A, i.e. the transposed R of a QR decomposition of A^T).
Eigen::Matrix2d triangularise(const Eigen::Matrix2d& a);

/// Rank-one Cholesky update in place: L L^T <- L L^T + sign * v v^T (sign = +1 or -1).
/// Returns false (L unspecified) when a downdate would lose positive definiteness, when L is
/// singular (a zero diagonal: the column-wise recurrence divides by it) or when a number is
/// not finite.
bool cholUpdate(Eigen::Matrix2d& sqrt_cov, Eigen::Vector2d v, double sign);

/// A square-root Gaussian the filter can use: finite mean and factor, a positive diagonal, and
/// a covariance whose entries and determinant are finite and non-zero in double precision (so
/// that its entropy, its Mahalanobis metric and its sigma points are all finite).
bool isUsable(const SqrtGaussian2& g);

/// Scaled unscented transform weights for a 2-D state (Julier; van der Merwe's alpha/beta/kappa):
/// lambda = alpha^2 (n + kappa) - n, sigma points m and m +- gamma L_i with gamma = sqrt(n + lambda).
struct UnscentedWeights {
  double gamma = 0.0;
  double mean0 = 0.0, cov0 = 0.0;  ///< weights of the central point
  double other = 0.0;              ///< weight of each of the 2n outer points (mean and covariance)

  static UnscentedWeights make(double alpha, double beta, double kappa);
};

/// The 2n + 1 = 5 sigma points of a 2-D Gaussian: column 0 is the mean, then +gamma L_i, -gamma L_i.
Eigen::Matrix<double, 2, 5> sigmaPoints(const SqrtGaussian2& g, const UnscentedWeights& w);

/// Mean and covariance of f(x) for x ~ g, by the unscented transform (f: R^2 -> R^2).
template <class F>
void unscentedTransform(const SqrtGaussian2& g, const UnscentedWeights& w, F f, Eigen::Vector2d& mean,
                        Eigen::Matrix2d& cov) {
  const Eigen::Matrix<double, 2, 5> x = sigmaPoints(g, w);
  Eigen::Matrix<double, 2, 5> y;
  for (int i = 0; i < 5; ++i) y.col(i) = f(Eigen::Vector2d(x.col(i)));
  mean = w.mean0 * y.col(0);
  for (int i = 1; i < 5; ++i) mean += w.other * y.col(i);
  cov = w.cov0 * (y.col(0) - mean) * (y.col(0) - mean).transpose();
  for (int i = 1; i < 5; ++i) cov += w.other * (y.col(i) - mean) * (y.col(i) - mean).transpose();
}

/// A scalar measurement function of the state, e.g. the azimuth atan2(y, x).
using MeasurementFunction = double (*)(const Eigen::Vector2d& state);

/// Azimuth of a head-frame position: theta = atan2(y, x) (design.md section 2).
double bearing(const Eigen::Vector2d& state);

/// Result of one scalar square-root UKF update.
struct ScalarUpdate {
  double predicted = 0.0;       ///< z_hat, the predicted measurement (unwrapped near h(mean))
  double innovation = 0.0;      ///< wrap(z - z_hat)
  double innovation_var = 0.0;  ///< S = P_zz + R
  /// predicted, innovation and innovation_var are finite and S > 0: the predictive density
  /// N(innovation; 0, S) of the measurement is defined (false: a non-finite z, r_var or
  /// measurement image; nothing else is then meaningful).
  bool innovation_ok = false;
  bool ok = false;  ///< g was updated; false (g untouched) when innovation_ok is
                    ///< false or the covariance downdate failed
};

/// Square-root UKF update of g with the scalar angular measurement z ~ N(h(s), r_var).
/// Sigma-point images are unwrapped relative to h(mean) and the innovation is wrapped to
/// (-pi, pi], so the measurement may be an azimuth anywhere on the circle; for a function whose
/// values stay within pi of each other the wrapping is the identity.
/// On success g is the posterior: mean + K nu, and L downdated by the column K sqrt(S); a
/// posterior that would not be isUsable() counts as a failed downdate.
ScalarUpdate sqrtUkfUpdate(SqrtGaussian2& g, const UnscentedWeights& w, MeasurementFunction h, double z, double r_var);

}  // namespace binloc
