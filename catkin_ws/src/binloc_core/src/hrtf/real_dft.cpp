#include "binloc/hrtf/real_dft.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <utility>

#include <fftw3.h>

namespace binloc {
namespace {

enum class Direction { kForward, kInverse };

// One plan per (size, direction), made on scratch buffers and executed with FFTW's new-array
// interface on buffers from fftw_malloc (aligned for SIMD, as the plan assumes).
fftw_plan cachedPlan(size_t fft_size, Direction direction) {
  static std::map<std::pair<size_t, Direction>, fftw_plan> plans;
  std::lock_guard<std::mutex> lock(fftwPlannerMutex());
  fftw_plan& plan = plans[{fft_size, direction}];
  if (!plan) {
    double* real = fftw_alloc_real(fft_size);
    fftw_complex* bins = fftw_alloc_complex(fft_size / 2 + 1);
    const int n = static_cast<int>(fft_size);
    const unsigned flags = FFTW_ESTIMATE;
    plan = direction == Direction::kForward ? fftw_plan_dft_r2c_1d(n, real, bins, flags)
                                            : fftw_plan_dft_c2r_1d(n, bins, real, flags);
    fftw_free(real);
    fftw_free(bins);
  }
  return plan;
}

// fftw_malloc'd arrays, freed on scope exit.
struct RealBuffer {
  explicit RealBuffer(size_t n) : data(fftw_alloc_real(n)) {}
  ~RealBuffer() { fftw_free(data); }
  double* data;
};
struct ComplexBuffer {
  explicit ComplexBuffer(size_t n) : data(fftw_alloc_complex(n)) {}
  ~ComplexBuffer() { fftw_free(data); }
  fftw_complex* data;
};

template <typename T>
std::vector<std::complex<double>> forward(const T* x, size_t n, size_t fft_size) {
  RealBuffer in(fft_size);
  ComplexBuffer out(fft_size / 2 + 1);
  const size_t copied = std::min(n, fft_size);
  std::copy(x, x + copied, in.data);
  std::fill(in.data + copied, in.data + fft_size, 0.0);
  fftw_execute_dft_r2c(cachedPlan(fft_size, Direction::kForward), in.data, out.data);
  const auto* bins = reinterpret_cast<const std::complex<double>*>(out.data);
  return std::vector<std::complex<double>>(bins, bins + fft_size / 2 + 1);
}

}  // namespace

std::mutex& fftwPlannerMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::complex<double>> realDft(const float* x, size_t n, size_t fft_size) { return forward(x, n, fft_size); }
std::vector<std::complex<double>> realDft(const double* x, size_t n, size_t fft_size) {
  return forward(x, n, fft_size);
}

std::vector<double> inverseRealDftFull(const std::vector<std::complex<double>>& X, size_t fft_size) {
  const size_t bins = fft_size / 2 + 1, given = std::min(X.size(), bins);
  ComplexBuffer in(bins);  // FFTW's c2r destroys its input: work on a copy of the bins
  auto* spectrum = reinterpret_cast<std::complex<double>*>(in.data);
  std::copy_n(X.begin(), given, spectrum);
  std::fill(spectrum + given, spectrum + bins, 0.0);
  RealBuffer out(fft_size);
  fftw_execute_dft_c2r(cachedPlan(fft_size, Direction::kInverse), in.data, out.data);
  std::vector<double> signal(out.data, out.data + fft_size);
  for (double& v : signal) v /= static_cast<double>(fft_size);
  return signal;
}

std::vector<float> inverseRealDft(const std::vector<std::complex<double>>& X, size_t fft_size, size_t n) {
  const std::vector<double> full = inverseRealDftFull(X, fft_size);
  return std::vector<float>(full.begin(), full.begin() + std::min(n, fft_size));
}

}  // namespace binloc
