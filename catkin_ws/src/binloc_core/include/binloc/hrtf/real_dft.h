#pragma once
// Real DFTs of arbitrary length for set-up work (HRTF processing, filter design, tests): not for
// a real-time loop (they allocate their result).
//
// FFTW plans are reused: making one costs as much as tens of transforms of the same size, and
// loading the HRTF ring needs thousands of transforms of a few sizes. Plans are made once per
// size (FFTW_ESTIMATE) under fftwPlannerMutex(), and kept for the life of the process.
#include <complex>
#include <cstddef>
#include <mutex>
#include <vector>

namespace binloc {

/// FFTW's planner (making and destroying plans) is not thread-safe, and nodelets in one
/// manager set up in parallel: every plan binloc makes or destroys goes through this lock.
std::mutex& fftwPlannerMutex();
template <typename Planning>
auto withFftwPlanner(Planning planning) {
  std::lock_guard<std::mutex> lock(fftwPlannerMutex());
  return planning();
}

/// Real DFT of x zero-padded (or truncated) to fft_size points: bins 0..fft_size/2.
std::vector<std::complex<double>> realDft(const float* x, size_t n, size_t fft_size);
std::vector<std::complex<double>> realDft(const double* x, size_t n, size_t fft_size);

/// Inverse of realDft, 1/fft_size included: the real signal of fft_size points whose bins
/// 0..fft_size/2 are X (missing bins are zero, extra ones ignored).
std::vector<double> inverseRealDftFull(const std::vector<std::complex<double>>& X, size_t fft_size);

/// The first n samples of inverseRealDftFull, as floats.
std::vector<float> inverseRealDft(const std::vector<std::complex<double>>& X, size_t fft_size, size_t n);

}  // namespace binloc
