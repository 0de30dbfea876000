// binloc_render_frames: the benchmark's test frames, rendered once with the library's renderer so
// that every method (ours and the peers) is scored on the same samples.
//
// usage: binloc_render_frames --source band|FILE.wav --snr DB --out PREFIX
//                             [--azimuths FIRST:STEP:COUNT] [--windows N] [--distance M] [--seed S]
//
// For each azimuth (degrees, head frame, REP-103) the source is placed at --distance metres and
// N consecutive 50 ms windows are rendered (KEMAR, renderer's SNR definition, its sensor noise).
// Between azimuths the source jumps during one discarded settling window, so every written
// window is a static scene. Writes
//   PREFIX.wav  float32 stereo (0 = left ear) at the HRTF rate, the written windows back to back;
//   PREFIX.csv  window,start_frame,azimuth_deg,clean_power: one row per window, clean_power =
//               mean square of the noise-free ear signals (same source samples), to tell the
//               windows in which a gated source such as speech is actually on.
// --source band: the seed paper's source, white noise through a 1 kHz wide band-pass centred on
// 1 kHz. Otherwise channel 0 of a WAV (resampled to the HRTF rate), looped.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/io/resample.h"
#include "binloc/io/wav.h"
#include "binloc/render/binaural_renderer.h"

namespace {

constexpr const char* kUsage =
    "usage: binloc_render_frames --source band|FILE.wav --snr DB --out PREFIX "
    "[--azimuths FIRST:STEP:COUNT] [--windows N] [--distance M] [--seed S]";
constexpr double kWindowS = 0.05;

struct Options {
  std::string source, out;
  double snr_db = NAN, first_deg = 2.5, step_deg = 10.0, distance = 1.0;
  int count = 36, windows = 20;
  unsigned long seed = 1;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
    const std::string v = argv[++i];
    if (arg == "--source")
      o.source = v;
    else if (arg == "--out")
      o.out = v;
    else if (arg == "--snr")
      o.snr_db = std::stod(v);
    else if (arg == "--windows")
      o.windows = std::stoi(v);
    else if (arg == "--distance")
      o.distance = std::stod(v);
    else if (arg == "--seed")
      o.seed = std::stoul(v);
    else if (arg == "--azimuths") {
      if (std::sscanf(v.c_str(), "%lf:%lf:%d", &o.first_deg, &o.step_deg, &o.count) != 3)
        throw std::invalid_argument("--azimuths wants FIRST:STEP:COUNT, got '" + v + "'");
    } else
      throw std::invalid_argument("unknown argument '" + arg + "'");
  }
  if (o.source.empty() || o.out.empty() || std::isnan(o.snr_db))
    throw std::invalid_argument("--source, --snr and --out are required");
  if (o.windows < 1 || o.count < 1 || !(o.distance > 0.0))
    throw std::invalid_argument("--windows and the azimuth count must be >= 1 and --distance > 0");
  return o;
}

std::unique_ptr<binloc::SignalSource> makeSource(const Options& o, double fs, const binloc::AudioBuffer* recording) {
  if (o.source == "band") return std::make_unique<binloc::BandNoiseSource>(fs, 1000.0, 1000.0, o.seed);
  return std::make_unique<binloc::WavSource>(*recording, fs);
}

void run(const Options& o) {
  const binloc::HrtfSet hrtf = binloc::HrtfSet::load();
  const double fs = hrtf.sampleRate();
  binloc::AudioBuffer recording;
  if (o.source != "band") {
    recording = binloc::readWav(o.source);
    if (recording.sample_rate != fs) recording = binloc::resample(recording, fs);
  }
  binloc::RendererParams noisy;
  noisy.snr_db = o.snr_db;
  noisy.noise_seed = o.seed + 1000;
  binloc::RendererParams clean = noisy;
  clean.snr_db = INFINITY;
  // Two renderers fed by identical sources (same seed or recording): one with the sensor noise,
  // one without, so the clean power is that of the very samples in the noisy file.
  binloc::BinauralRenderer with_noise(hrtf, fs, makeSource(o, fs, &recording), noisy);
  binloc::BinauralRenderer noise_free(hrtf, fs, makeSource(o, fs, &recording), clean);

  const size_t window = static_cast<size_t>(std::lround(kWindowS * fs));
  binloc::AudioBuffer out;
  out.sample_rate = fs;
  out.channels = 2;
  out.samples.reserve(2 * window * o.windows * o.count);
  std::ofstream csv(o.out + ".csv");
  if (!csv) throw std::runtime_error(o.out + ".csv: cannot create output file");
  csv << "window,start_frame,azimuth_deg,clean_power\n";
  std::vector<float> x(2 * window), c(2 * window);
  Eigen::Vector2d previous(o.distance, 0.0);
  size_t index = 0;
  for (int a = 0; a < o.count; ++a) {
    const double deg = binloc::rad2deg(binloc::wrapAngle(binloc::deg2rad(o.first_deg + a * o.step_deg)));
    const Eigen::Vector2d p =
        o.distance * Eigen::Vector2d(std::cos(binloc::deg2rad(deg)), std::sin(binloc::deg2rad(deg)));
    // Settling window (crossfade to the new HRIR, filter history): rendered, not written.
    with_noise.render(previous, p, x.data(), window);
    noise_free.render(previous, p, c.data(), window);
    previous = p;
    for (int w = 0; w < o.windows; ++w, ++index) {
      with_noise.render(p, p, x.data(), window);
      noise_free.render(p, p, c.data(), window);
      double power = 0.0;
      for (float v : c) power += static_cast<double>(v) * v;
      char line[128];
      std::snprintf(line, sizeof line, "%zu,%zu,%.3f,%.6e\n", index, index * window, deg, power / c.size());
      csv << line;
      out.samples.insert(out.samples.end(), x.begin(), x.end());
    }
  }
  binloc::writeWav(o.out + ".wav", out, binloc::WavFormat::kFloat32);
  if (!csv.flush()) throw std::runtime_error(o.out + ".csv: write failed");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    run(parse(argc, argv));
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "binloc_render_frames: " << e.what() << "\n" << kUsage << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "binloc_render_frames: " << e.what() << "\n";
    return 1;
  }
}
