// binloc_azimuth --wav IN.wav --out AZ.csv [--hrtf FILE.sofa] [--params FILE.yaml]
//
// Stage 1 offline: the azimuth pseudo-likelihood of each analysis window of a binaural
// recording (channel 0 = left ear), at the recording's own rate (the HRIRs are brought to it).
// The CSV columns and the exit statuses are in kColumns and --help.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "binloc/hrtf/hrtf_set.h"
#include "binloc/io/cli.h"
#include "binloc/io/wav.h"
#include "binloc/io/yaml_params.h"
#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/rt/angles.h"

namespace {

constexpr const char* kColumns =
    "Writes AZ.csv with the header\n  t,azimuth_deg,peak2_deg,active,statistic\none row per window: t = end of the "
    "window in s from the first sample (when the result is available), azimuth_deg = best azimuth in the head frame "
    "(0 ahead, +90 left, (-180, 180]), peak2_deg = the second likelihood peak (empty if none), active = 0/1, "
    "statistic = the activity statistic. Windows stage 1 refuses (NaN/Inf, clipped or all-zero samples) give empty "
    "azimuth fields and active 0.\n";

struct Options {
  std::string wav, out, hrtf = binloc::kDefaultSofaPath, params;
};

int run(const Options& o) {
  const binloc::LikelihoodParams params =
      o.params.empty() ? binloc::LikelihoodParams{}
                       : binloc::paramsFromYaml<binloc::LikelihoodParams>(binloc::loadYamlFile(o.params)["likelihood"]);
  const binloc::AudioBuffer audio = binloc::readWav(o.wav);
  if (audio.channels != 2)
    throw std::runtime_error(o.wav + ": need 2 channels (0 = left ear, 1 = right ear), file has " +
                             std::to_string(audio.channels));
  const binloc::HrtfSet hrtf = binloc::HrtfSet::load(o.hrtf, 1.0, audio.sample_rate);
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
  namespace cli = binloc::cli;
  Options o;
  CLI::App app{"Stage 1 offline: the azimuth pseudo-likelihood of each analysis window of a binaural recording.",
               "binloc_azimuth"};
  cli::setUp(&app, BINLOC_VERSION);
  app.add_option("--wav", o.wav, "the recording, 2 channels (0 = left ear), any rate")->required();
  app.add_option("--out", o.out, "AZ.csv to write")->required();
  app.add_option("--hrtf", o.hrtf, "the HRTF (SOFA), brought to the recording's rate");
  app.add_option("--params", o.params, "parameter file: its likelihood section sets stage 1");
  app.footer(std::string(kColumns) + cli::exitStatuses("unreadable or unfit WAV, HRTF or parameter file"));
  if (const int status = cli::parse(&app, argc, argv); status >= 0) return status;
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "binloc_azimuth: " << e.what() << "\n";
    return cli::kBadInput;
  }
}
