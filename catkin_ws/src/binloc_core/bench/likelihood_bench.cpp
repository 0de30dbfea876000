// Stage-1 benchmarks.
//
// BM_ProcessWindow: time of AzimuthEstimator::process for one 50 ms window, 2 channels at
// 44.1 kHz, 1-degree grid (360 directions), default parameters. Goal: <= 0.2 ms on one core.
//
// BM_ProcessWindowElevated/<band_high_hz>: the same with the rings from -20 to +40 deg elevation
// (the default likelihood range; 792 directions) and the band from 500 Hz to band_high_hz.
// Goal: <= 0.2 ms.
//
// BM_Construct/<rate_hz>: AzimuthEstimator construction with default parameters (the HRTF loaded
// once outside the loop): FFTW plan, band HRTF weights, the fixed-direction law and the
// detector's null-law calibration (4000 simulated noise windows). It is the start-up cost of
// every tool and node (binloc_replay, binloc_sim, the component); goal <= 50 ms.
//
// BM_AzimuthSpread/<snr_db>/<azimuth_deg>: RMS error of the best azimuth (front/back resolved
// to the nearer of truth and mirror) over 400 windows of the paper's source (band noise, 1 kHz
// centre, 1 kHz wide) rendered at 1 m at the given SNR (renderer's definition), against the
// Cramer-Rao bound for the interaural time delay converted to azimuth. Counters: rms_deg,
// crb_deg, ratio (= rms / crb; goal <= 1.5 at 10 dB and above).
//
// CRB used (Knapp & Carter 1976, time delay between two sensors with independent noises):
//   var(tau) >= [ 2 T integral_{f_lo}^{f_hi} (2 pi f)^2 SNR_L(f) SNR_R(f) / (1 + SNR_L(f) + SNR_R(f)) df ]^-1
// with T the window duration, SNR_e(f) = S(f) |H_e(theta, f)|^2 / (r^2 N(f)) the per-frequency
// SNR at ear e (S the source's one-sided spectral density, N = 2 s_n^2 / fs the noise's), over
// the analysis band [500, 1500] Hz. Then std(theta) >= std(tau) / |dITD/dtheta|, with the ITD
// slope taken from the HRTF set's interaural delays (central difference over +-2 deg). This
// bound uses the delay cue only; the estimator also uses level differences, so it may go
// below it (ratio < 1), notably where the ITD slope is small. Counters crb_full_deg and
// ratio_full: the bound of every cue of the HRTF model (Whittle's, azimuth_crb.h), which no
// unbiased estimator can beat (ratio_full >= 1 up to the Monte Carlo error).
#include <cmath>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "binloc/rt/angles.h"
#include "binloc/likelihood/azimuth_crb.h"
#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/render/binaural_renderer.h"

namespace binloc {
namespace {

const HrtfSet& kemar() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0);
  return set;
}

void BM_ProcessWindow(benchmark::State& state) {
  const double fs = kemar().sampleRate();
  AzimuthEstimator est(kemar(), fs);
  BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 1));
  std::vector<float> x(2 * est.windowFrames());
  const Eigen::Vector2d p(1.0, 0.5);
  ren.render(p, p, x.data(), est.windowFrames());
  for (auto _ : state) benchmark::DoNotOptimize(est.process(x.data(), est.windowFrames()).best_azimuth);
  state.counters["window_ms"] = 1e3 * est.windowFrames() / fs;
}
BENCHMARK(BM_ProcessWindow)->Unit(benchmark::kMicrosecond);

// The same with the rings of -20 to +40 deg every 10 deg, the likelihood marginalised over them
// (likelihood.elevation_min_deg/max_deg): what the component and binloc_replay run when asked.
void BM_ProcessWindowElevated(benchmark::State& state) {
  LikelihoodParams params;
  params.elevation_min_deg = -20.0;
  params.elevation_max_deg = 40.0;
  static const HrtfSet elevated = HrtfSet::load(kDefaultSofaPath, 1.0, 0.0, params.elevationsDeg());
  const double fs = elevated.sampleRate();
  params.band_high_hz = static_cast<double>(state.range(0));
  AzimuthEstimator est(elevated, fs, params);
  BinauralRenderer ren(elevated, fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 1));
  std::vector<float> x(2 * est.windowFrames());
  const Eigen::Vector2d p(1.0, 0.5);
  ren.render(p, p, x.data(), est.windowFrames());
  for (auto _ : state) benchmark::DoNotOptimize(est.process(x.data(), est.windowFrames()).best_azimuth);
  state.counters["directions"] = static_cast<double>(360 + 72 * elevated.elevated().size());
}
BENCHMARK(BM_ProcessWindowElevated)
    ->Arg(1500)
    ->Arg(3000)
    ->Arg(4000)
    ->ArgName("band_high_hz")
    ->Unit(benchmark::kMicrosecond);

void BM_Construct(benchmark::State& state) {
  const double fs = static_cast<double>(state.range(0));
  static const HrtfSet at48k = HrtfSet::load(kDefaultSofaPath, 1.0, 48000.0);
  const HrtfSet& hrtf = fs == kemar().sampleRate() ? kemar() : at48k;
  for (auto _ : state) {
    AzimuthEstimator est(hrtf, fs);
    benchmark::DoNotOptimize(est.nullShape());
  }
}
BENCHMARK(BM_Construct)->Arg(44100)->Arg(48000)->ArgName("rate_hz")->Unit(benchmark::kMillisecond);

double crbAzimuthDeg(double azimuth_deg, double distance, const BandNoiseSource& src, double noise_std,
                     const LikelihoodParams& p) {
  const HrtfSet& h = kemar();
  const double fs = h.sampleRate();
  const size_t fft = 4096;
  const size_t lo = static_cast<size_t>(std::ceil(p.band_low_hz * fft / fs)),
               hi = static_cast<size_t>(std::floor(p.band_high_hz * fft / fs));
  const HrtfBins hb = h.frequencyResponse(h.nearestIndex(deg2rad(azimuth_deg)), fft, lo, hi);
  const double noise_density = 2.0 * noise_std * noise_std / fs, df = fs / fft;
  double fisher = 0.0;
  for (size_t k = lo; k <= hi; ++k) {
    const double f = k * df, s = src.spectralDensity(f) / (distance * distance);
    const double snr_l = s * std::norm(hb.left[k - lo]) / noise_density,
                 snr_r = s * std::norm(hb.right[k - lo]) / noise_density;
    fisher += std::pow(2.0 * kPi * f, 2) * snr_l * snr_r / (1.0 + snr_l + snr_r) * df;
  }
  fisher *= 2.0 * p.window_s;
  const double slope =
      (h.itd(h.nearestIndex(deg2rad(azimuth_deg + 2))) - h.itd(h.nearestIndex(deg2rad(azimuth_deg - 2)))) /
      deg2rad(4.0);  // s/rad
  return rad2deg(1.0 / std::sqrt(fisher) / std::abs(slope));
}

void BM_AzimuthSpread(benchmark::State& state) {
  const double snr_db = static_cast<double>(state.range(0)), deg = static_cast<double>(state.range(1));
  const double fs = kemar().sampleRate(), truth = deg2rad(deg);
  LikelihoodParams params;
  RendererParams rp;
  rp.snr_db = snr_db;
  AzimuthEstimator est(kemar(), fs, params);
  BandNoiseSource reference(fs, 1000, 1000, 0);
  BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 17), rp);
  const Eigen::Vector2d p(std::cos(truth), std::sin(truth));
  std::vector<float> x(2 * est.windowFrames());
  double se = 0.0;
  size_t n = 0;
  for (auto _ : state) {
    ren.render(p, p, x.data(), est.windowFrames());
    const WindowResult& r = est.process(x.data(), est.windowFrames());
    const double e = std::min(std::abs(angleDiff(r.best_azimuth, truth)),
                              std::abs(angleDiff(r.best_azimuth, frontBackMirror(truth))));
    se += e * e;
    ++n;
  }
  const double rms = rad2deg(std::sqrt(se / n)), crb = crbAzimuthDeg(deg, 1.0, reference, ren.noiseStd(), params);
  state.counters["rms_deg"] = rms;
  state.counters["crb_deg"] = crb;
  state.counters["ratio"] = rms / crb;
  const double full = rad2deg(azimuthCrb(
      kemar(), truth, [&reference](double f) { return reference.spectralDensity(f); },
      2.0 * ren.noiseStd() * ren.noiseStd() / fs, est.windowFrames() / fs, params.band_low_hz, params.band_high_hz));
  state.counters["crb_full_deg"] = full;
  state.counters["ratio_full"] = rms / full;
}
BENCHMARK(BM_AzimuthSpread)
    ->ArgsProduct({{0, 10, 20}, {0, 30, 60}})
    ->ArgNames({"snr_db", "az_deg"})
    ->Iterations(400)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace binloc

BENCHMARK_MAIN();
