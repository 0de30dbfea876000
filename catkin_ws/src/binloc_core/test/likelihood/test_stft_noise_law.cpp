#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/likelihood/stft_noise_law.h"

namespace binloc {
namespace {

// The STFT band coefficients are X = A x for white x: covariance A A^H, pseudo-covariance A A^T,
// with A built here explicitly (frames x bins rows of windowed DFT kernels over the signal).
// An asymmetric window and three overlapping frames exercise every lag and both completions.
TEST(StftNoiseLaw, EqualsExplicitLinearMap) {
  const size_t n = 64, hop = 24, frames = 3, lo = 3, hi = 9, bins = hi - lo + 1;
  std::vector<double> w(n);
  for (size_t i = 0; i < n; ++i) w[i] = 0.5 - 0.5 * std::cos(2 * kPi * i / n) + 0.1 * std::sin(static_cast<double>(i));
  const StftNoiseLaw law = stftNoiseLaw(w, hop, frames, lo, hi);
  const size_t samples = (frames - 1) * hop + n;
  Eigen::MatrixXcd a =
      Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(frames * bins), static_cast<Eigen::Index>(samples));
  for (size_t t = 0; t < frames; ++t)
    for (size_t k = lo; k <= hi; ++k)
      for (size_t i = 0; i < n; ++i)
        a(static_cast<Eigen::Index>(t * bins + k - lo), static_cast<Eigen::Index>(t * hop + i)) =
            w[i] * std::polar(1.0, -2 * kPi * static_cast<double>(k * i) / n);
  const Eigen::MatrixXcd cov = a * a.adjoint(), pseudo = a * a.transpose();
  EXPECT_LT((cov - law.covariance).norm(), 1e-12 * cov.norm());
  EXPECT_LT((pseudo - law.pseudo).norm(), 1e-12 * cov.norm());
  EXPECT_GT(pseudo.norm(), 1e-3 * cov.norm());  // the pseudo-covariance matters here

  Eigen::MatrixXd real(2 * a.rows(), a.cols());
  real << a.real(), a.imag();
  EXPECT_LT((real * real.transpose() - realCovariance(law)).norm(), 1e-12 * cov.norm());
}

// One periodic Hann frame, against its closed form: w = 1/2 - e^{j theta}/4 - e^{-j theta}/4, so
// w^2 = 3/8 - (e^{j theta} + e^{-j theta})/4 + (e^{2j theta} + e^{-2j theta})/16 and
// E[X_k conj X_k'] = DFT(w^2)(k - k') = 3N/8, -N/4, N/16, 0 at |k - k'| = 0, 1, 2, 3; no
// pseudo-covariance (DFT(w^2) at k + k' >= 20 is 0).
TEST(StftNoiseLaw, HannClosedForm) {
  const size_t n = 256;
  std::vector<double> w(n);
  for (size_t i = 0; i < n; ++i) w[i] = 0.5 - 0.5 * std::cos(2 * kPi * i / n);
  const StftNoiseLaw law = stftNoiseLaw(w, n / 2, 1, 10, 14);
  EXPECT_NEAR(law.covariance(0, 0).real(), 3.0 * n / 8, 1e-9);
  EXPECT_NEAR(law.covariance(0, 1).real(), -1.0 * n / 4, 1e-9);
  EXPECT_NEAR(law.covariance(0, 2).real(), 1.0 * n / 16, 1e-9);
  EXPECT_NEAR(std::abs(law.covariance(0, 3)), 0.0, 1e-9);
  EXPECT_NEAR(law.pseudo.norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace binloc
