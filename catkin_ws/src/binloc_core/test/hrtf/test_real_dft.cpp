// realDft / inverseRealDft against a direct DFT, on sizes FFTW handles with different
// algorithms (power of two, prime, mixed radix), and with plans shared between threads.
#include <cmath>
#include <complex>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/real_dft.h"

namespace binloc {
namespace {

std::vector<std::complex<double>> directDft(const std::vector<float>& x, size_t fft_size) {
  std::vector<std::complex<double>> out(fft_size / 2 + 1);
  for (size_t k = 0; k < out.size(); ++k)
    for (size_t i = 0; i < x.size() && i < fft_size; ++i)
      out[k] += static_cast<double>(x[i]) * std::polar(1.0, -2.0 * kPi * static_cast<double>(k * i) / fft_size);
  return out;
}

std::vector<float> randomSignal(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  std::vector<float> x(n);
  for (float& v : x) v = normal(rng);
  return x;
}

TEST(RealDft, MatchesTheDirectDftWithZeroPaddingAndTruncation) {
  for (size_t fft_size : {64u, 97u, 1500u}) {
    for (size_t n : {fft_size / 2, fft_size, fft_size + 7}) {  // padded, exact, truncated
      const std::vector<float> x = randomSignal(n, static_cast<unsigned>(fft_size + n));
      const auto fast = realDft(x.data(), x.size(), fft_size);
      const auto slow = directDft(x, fft_size);
      ASSERT_EQ(fast.size(), slow.size());
      for (size_t k = 0; k < fast.size(); ++k)
        EXPECT_NEAR(std::abs(fast[k] - slow[k]), 0.0, 1e-9) << fft_size << " " << k;
    }
  }
}

TEST(RealDft, InverseRecoversTheSignal) {
  for (size_t fft_size : {64u, 97u, 1500u}) {
    const std::vector<float> x = randomSignal(fft_size, 7);
    const std::vector<float> back = inverseRealDft(realDft(x.data(), x.size(), fft_size), fft_size, fft_size);
    ASSERT_EQ(back.size(), x.size());
    for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(back[i], x[i], 1e-5) << fft_size << " " << i;
  }
}

TEST(RealDft, ThreadsSharingPlansGetTheSameResult) {
  const std::vector<float> x = randomSignal(300, 3);
  const auto expected = directDft(x, 331);
  std::vector<double> worst(4, 0.0);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < worst.size(); ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 50; ++repeat) {  // the first calls race to make the plan
        const auto got = realDft(x.data(), x.size(), 331 + (repeat % 2) * 2);
        if (repeat % 2) continue;
        for (size_t k = 0; k < got.size(); ++k) worst[t] = std::max(worst[t], std::abs(got[k] - expected[k]));
      }
    });
  for (auto& thread : threads) thread.join();
  for (double w : worst) EXPECT_LT(w, 1e-9);
}

}  // namespace
}  // namespace binloc
