// binloc_azimuth --wav IN.wav --out AZ.csv [--hrtf FILE.sofa] [--params FILE.yaml]
//
// Stage 1 offline: the azimuth pseudo-likelihood of each analysis window of a binaural
// recording (channel 0 = left ear). Writes AZ.csv with the header
//   t,azimuth_deg,peak2_deg,active,statistic
// one row per window: t = end of the window in seconds from the first sample (the time at
// which the result is available), azimuth_deg = best azimuth in the head frame (0 ahead, +90
// left, (-180, 180]), peak2_deg = the second likelihood peak (empty if none), active = 0/1,
// statistic = the activity statistic. Windows with non-finite or all-zero samples give empty
// azimuth fields and active 0. The WAV is resampled to the HRTF's rate when they differ.
// The optional YAML file's `likelihood:` section sets LikelihoodParams (same key names).
// Exit status: 0 on success, 1 on bad input (one-line reason on stderr), 2 on bad usage.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/io/resample.h"
#include "binloc/io/wav.h"
#include "binloc/io/yaml_params.h"
#include "binloc/likelihood/azimuth_estimator.h"

namespace {

constexpr const char* kUsage =
    "usage: binloc_azimuth --wav IN.wav --out AZ.csv [--hrtf FILE.sofa] [--params FILE.yaml]";

struct Options {
  std::string wav, out, hrtf = binloc::kDefaultSofaPath, params;
};

bool parse(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      error.clear();
      return false;
    }
    std::string* target = arg == "--wav"      ? &o.wav
                          : arg == "--out"    ? &o.out
                          : arg == "--hrtf"   ? &o.hrtf
                          : arg == "--params" ? &o.params
                                              : nullptr;
    if (!target) {
      error = "unknown argument '" + arg + "'";
      return false;
    }
    if (i + 1 >= argc) {
      error = arg + " needs a value";
      return false;
    }
    *target = argv[++i];
  }
  if (o.wav.empty() || o.out.empty()) {
    error = "--wav and --out are required";
    return false;
  }
  return true;
}

int run(const Options& o) {
  const binloc::LikelihoodParams params =
      o.params.empty() ? binloc::LikelihoodParams{}
                       : binloc::paramsFromYaml<binloc::LikelihoodParams>(binloc::loadYamlFile(o.params)["likelihood"]);
  binloc::AudioBuffer audio = binloc::readWav(o.wav);
  if (audio.channels != 2)
    throw std::runtime_error(o.wav + ": need 2 channels (0 = left ear, 1 = right ear), file has " +
                             std::to_string(audio.channels));
  const binloc::HrtfSet hrtf = binloc::HrtfSet::load(o.hrtf);
  if (audio.sample_rate != hrtf.sampleRate()) audio = binloc::resample(audio, hrtf.sampleRate());
  binloc::AzimuthEstimator estimator(hrtf, hrtf.sampleRate(), params);
  const size_t window = estimator.windowFrames();
  if (audio.frames() < window)
    throw std::runtime_error(o.wav + ": shorter than one analysis window (" + std::to_string(params.window_s) + " s)");

  std::ofstream out(o.out);
  if (!out) throw std::runtime_error(o.out + ": cannot create output file");
  out << "t,azimuth_deg,peak2_deg,active,statistic\n";
  char line[160];
  for (size_t start = 0; start + window <= audio.frames(); start += window) {
    const binloc::WindowResult& r = estimator.process(audio.samples.data() + 2 * start, window);
    const double t = static_cast<double>(start + window) / hrtf.sampleRate();
    if (!r.valid) {
      std::snprintf(line, sizeof line, "%.6f,,,0,0\n", t);
    } else {
      char peak2[32] = "";
      if (r.peak_azimuth.size() > 1) std::snprintf(peak2, sizeof peak2, "%.3f", binloc::rad2deg(r.peak_azimuth[1]));
      std::snprintf(line, sizeof line, "%.6f,%.3f,%s,%d,%.4f\n", t, binloc::rad2deg(r.best_azimuth), peak2,
                    r.active ? 1 : 0, r.statistic);
    }
    out << line;
  }
  out.close();
  if (!out) throw std::runtime_error(o.out + ": write failed");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::string error;
  if (!parse(argc, argv, options, error)) {
    if (error.empty()) {
      std::cout << kUsage << "\n";
      return 0;
    }
    std::cerr << "binloc_azimuth: " << error << "\n" << kUsage << "\n";
    return 2;
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "binloc_azimuth: " << e.what() << "\n";
    return 1;
  }
}
