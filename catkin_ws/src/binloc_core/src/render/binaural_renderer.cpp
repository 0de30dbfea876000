#include "binloc/render/binaural_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Core>

#include "binloc/rt/angles.h"

namespace binloc {
namespace {

size_t nextPow2(size_t n) {
  size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

// 4-point (cubic) Lagrange interpolation of x at mu in [0, 1) between xm1, x0, x1, x2 at -1..2.
inline double lagrange4(double xm1, double x0, double x1, double x2, double mu) {
  const double c_m1 = -mu * (mu - 1.0) * (mu - 2.0) / 6.0;
  const double c0 = (mu + 1.0) * (mu - 1.0) * (mu - 2.0) / 2.0;
  const double c1 = -(mu + 1.0) * mu * (mu - 2.0) / 2.0;
  const double c2 = (mu + 1.0) * mu * (mu - 1.0) / 6.0;
  return c_m1 * xm1 + c0 * x0 + c1 * x1 + c2 * x2;
}

// Eigen's explicitly vectorised dot product (a plain float loop is not vectorised without
// -ffast-math, which would have to reassociate the sum): the HRIR filters' inner loop.
inline float dot(const float* a, const float* b, size_t n) {
  using Vec = Eigen::Map<const Eigen::VectorXf>;
  return Vec(a, static_cast<Eigen::Index>(n)).dot(Vec(b, static_cast<Eigen::Index>(n)));
}

}  // namespace

BinauralRenderer::BinauralRenderer(const HrtfSet& hrtf, double sample_rate, std::unique_ptr<SignalSource> source,
                                   const RendererParams& params)
    : hrtf_(hrtf),
      sample_rate_(sample_rate),
      source_(std::move(source)),
      params_(params),
      taps_(hrtf.taps()),
      noise_rng_(params.noise_seed),
      normal_(0.0, 1.0) {
  if (std::abs(sample_rate - hrtf.sampleRate()) > 1e-6)
    throw std::invalid_argument("BinauralRenderer: renderer at " + std::to_string(sample_rate) + " Hz but HRTF at " +
                                std::to_string(hrtf.sampleRate()) + " Hz (load the HRTF at the renderer rate)");
  if (!source_) throw std::invalid_argument("BinauralRenderer: no signal source");
  if (params_.block == 0 || !(params_.speed_of_sound > 0.0) || !(params_.min_distance_m > 0.0) ||
      !(params_.max_distance_m > params_.min_distance_m) || !(params_.reference_distance_m > 0.0))
    throw std::invalid_argument("BinauralRenderer: need block > 0, c > 0, 0 < min_distance < max_distance");

  // Noise level from the SNR definition: P_s = integral of S(f) mean_e |H_e(0, f)|^2 df.
  if (std::isfinite(params_.snr_db)) {
    const size_t fft = nextPow2(8 * taps_);
    const HrtfBins h = hrtf.frequencyResponse(hrtf.nearestIndex(0.0), fft, 0, fft / 2);
    const double bin_hz = sample_rate / fft;
    double power = 0.0;
    for (size_t k = 0; k <= fft / 2; ++k)
      power += (k == 0 || k == fft / 2 ? 0.5 : 1.0) * bin_hz * source_->spectralDensity(k * bin_hz) * 0.5 *
               (std::norm(h.left[k]) + std::norm(h.right[k]));
    noise_std_ = std::sqrt(power / std::pow(10.0, params_.snr_db / 10.0));
  }

  const size_t max_delay =
      static_cast<size_t>(std::ceil(params_.max_distance_m / params_.speed_of_sound * sample_rate));
  emitted_.assign(nextPow2(max_delay + params_.block + taps_ + 8), 0.0f);
  emitted_mask_ = emitted_.size() - 1;
  at_head_.assign(taps_ - 1 + params_.block, 0.0f);
  block_scratch_.assign(params_.block, 0.0f);
  old_left_.assign(taps_, 0.0f);
  old_right_.assign(taps_, 0.0f);
  new_left_.assign(taps_, 0.0f);
  new_right_.assign(taps_, 0.0f);
}

void BinauralRenderer::setHrir(double azimuth, std::vector<float>* left, std::vector<float>* right) const {
  // Linear blend of the two grid HRIRs around the azimuth (their delays differ by a fraction
  // of a sample on a 1-degree grid, so the blend does not smear the delay).
  const size_t n = hrtf_.size();
  const double pos = wrapAngle(azimuth - hrtf_.azimuths().front()) / hrtf_.gridStep();
  const double base = std::floor(pos < 0.0 ? pos + n : pos);
  const double w = (pos < 0.0 ? pos + n : pos) - base;
  const size_t i0 = static_cast<size_t>(base) % n, i1 = (i0 + 1) % n;
  const std::vector<float>&l0 = hrtf_.left(i0), &l1 = hrtf_.left(i1), &r0 = hrtf_.right(i0), &r1 = hrtf_.right(i1);
  for (size_t k = 0; k < taps_; ++k) {
    (*left)[taps_ - 1 - k] = static_cast<float>((1.0 - w) * l0[k] + w * l1[k]);
    (*right)[taps_ - 1 - k] = static_cast<float>((1.0 - w) * r0[k] + w * r1[k]);
  }
}

// Fills the delay line with the source's past so that sound is at the ears from the first
// output sample (as if the source had been playing before), and the filter history with it.
void BinauralRenderer::prime() {
  source_->generate(emitted_.data(), emitted_.size());
  emitted_pos_ = 0;  // the oldest sample is overwritten next; emitted_[size-1] is time -1
  const double r = std::clamp(old_distance_, params_.min_distance_m, params_.max_distance_m);
  const double delay = r / params_.speed_of_sound * sample_rate_;
  const double gain = params_.reference_distance_m / r;
  const long size = static_cast<long>(emitted_.size());
  for (size_t j = 0; j + 1 < taps_; ++j) {
    // Time of at_head_[j] is j - (taps - 1); emitted time u sits at index (u + size) & mask.
    const double u = static_cast<double>(j) - static_cast<double>(taps_ - 1) - delay;
    const long base = static_cast<long>(std::floor(u));
    const double mu = u - base;
    auto at = [&](long t) { return emitted_[static_cast<size_t>(t + 4 * size) & emitted_mask_]; };
    at_head_[j] = static_cast<float>(gain * lagrange4(at(base - 1), at(base), at(base + 1), at(base + 2), mu));
  }
  setHrir(old_azimuth_, &old_left_, &old_right_);
  primed_ = true;
}

void BinauralRenderer::render(const Eigen::Vector2d& start, const Eigen::Vector2d& end, float* out, size_t frames) {
  if (!primed_) {
    old_azimuth_ = std::atan2(start.y(), start.x());
    old_distance_ = start.norm();
    prime();
  }
  const size_t block = params_.block, history = taps_ - 1;
  const double samples_per_metre = sample_rate_ / params_.speed_of_sound;
  size_t done = 0;
  while (done < frames) {
    const size_t m = std::min(block, frames - done);
    // Emit the block at the source (time of emitted_[emitted_pos_] is "now").
    const size_t first = emitted_pos_;
    source_->generate(block_scratch_.data(), m);
    for (size_t i = 0; i < m; ++i) emitted_[(first + i) & emitted_mask_] = block_scratch_[i];
    emitted_pos_ = (first + m) & emitted_mask_;

    // Geometry at the block's end; distance interpolated per sample, direction crossfaded.
    const Eigen::Vector2d p = start + (end - start) * (static_cast<double>(done + m) / static_cast<double>(frames));
    const double new_azimuth = std::atan2(p.y(), p.x()), new_distance = p.norm();
    for (size_t i = 0; i < m; ++i) {
      const double a = static_cast<double>(i + 1) / static_cast<double>(m);
      const double r =
          std::clamp((1.0 - a) * old_distance_ + a * new_distance, params_.min_distance_m, params_.max_distance_m);
      const double u = static_cast<double>(first + i) - r * samples_per_metre;
      const double base = std::floor(u);
      const double mu = u - base;
      const long b = static_cast<long>(base) + 4 * static_cast<long>(emitted_.size());
      auto at = [&](long t) { return emitted_[static_cast<size_t>(t) & emitted_mask_]; };
      at_head_[history + i] =
          static_cast<float>(params_.reference_distance_m / r * lagrange4(at(b - 1), at(b), at(b + 1), at(b + 2), mu));
    }
    const bool turning = new_azimuth != old_azimuth_;
    if (turning) setHrir(new_azimuth, &new_left_, &new_right_);
    for (size_t i = 0; i < m; ++i) {
      const float* x = at_head_.data() + i;
      float left = dot(old_left_.data(), x, taps_), right = dot(old_right_.data(), x, taps_);
      if (turning) {
        const float a = static_cast<float>(i + 1) / static_cast<float>(m);
        left += a * (dot(new_left_.data(), x, taps_) - left);
        right += a * (dot(new_right_.data(), x, taps_) - right);
      }
      out[2 * (done + i)] = left + static_cast<float>(noise_std_ * normal_(noise_rng_));
      out[2 * (done + i) + 1] = right + static_cast<float>(noise_std_ * normal_(noise_rng_));
    }
    if (turning) {
      old_left_.swap(new_left_);
      old_right_.swap(new_right_);
      old_azimuth_ = new_azimuth;
    }
    old_distance_ = new_distance;
    std::copy(at_head_.begin() + static_cast<long>(m), at_head_.begin() + static_cast<long>(m + history),
              at_head_.begin());
    done += m;
  }
}

}  // namespace binloc
