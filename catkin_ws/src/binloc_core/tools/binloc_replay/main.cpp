// binloc_replay --wav IN.wav --trajectory TRAJ.csv --out EST.csv [--hrtf FILE.sofa] [--params FILE.yaml]
// binloc_replay --bag IN.bag --out EST.csv [--audio-topic T] [--world-frame F] [--head-frame F] [--max-tf-gap S] [...]
// Stage 1 and stage 2 offline on a binaural recording and the head's trajectory in the world
// (design.md section 6), from a WAV file and a TRAJ.csv or from a bag's audio and tf
// (bag_recording.h); both go through the same checks and the same OfflinePipeline. Bad input
// exits 1 with a one-line reason on stderr.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "binloc/filter/filter_health.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/io/wav.h"
#include "binloc/replay/offline_pipeline.h"
#include "binloc/replay/trajectory.h"
#include "bag_recording.h"

namespace {

const char* const kUsage =
    "usage: binloc_replay (--wav IN.wav --trajectory TRAJ.csv | --bag IN.bag [--audio-topic TOPIC] [--world-frame "
    "FRAME] "
    "[--head-frame FRAME] [--max-tf-gap S]) --out EST.csv [--hrtf FILE.sofa] [--params FILE.yaml]";

const std::vector<std::string> kOptions = {"--wav",        "--trajectory", "--bag", "--audio-topic", "--world-frame",
                                           "--head-frame", "--max-tf-gap", "--out", "--hrtf",        "--params"};

std::map<std::string, std::string> parseArguments(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help") {
      std::cout << kUsage << "\n";
      std::exit(0);
    }
    if (std::find(kOptions.begin(), kOptions.end(), key) == kOptions.end())
      throw std::runtime_error("unknown argument '" + key + "'; " + kUsage);
    if (i + 1 >= argc) throw std::runtime_error(key + " needs a value; " + kUsage);
    args[key] = argv[++i];
  }
  const bool bag = args.count("--bag") > 0;
  if (bag && (args.count("--wav") || args.count("--trajectory")))
    throw std::runtime_error(std::string("--bag replaces --wav and --trajectory; give one or the other; ") + kUsage);
  for (const char* bag_only : {"--audio-topic", "--world-frame", "--head-frame", "--max-tf-gap"})
    if (!bag && args.count(bag_only)) throw std::runtime_error(std::string(bag_only) + " needs --bag; " + kUsage);
  for (const char* required :
       bag ? std::vector<const char*>{"--out"} : std::vector<const char*>{"--wav", "--trajectory", "--out"})
    if (!args.count(required)) throw std::runtime_error(std::string("missing ") + required + "; " + kUsage);
  return args;
}

// The two inputs, with the names their problems are reported under.
struct Recording {
  binloc::AudioBuffer audio;
  binloc::Trajectory trajectory;
  std::string audio_name, trajectory_name;
};

Recording readRecording(std::map<std::string, std::string>& args) {
  if (args.count("--bag")) {
    binloc::BagSelection selection;
    if (args.count("--audio-topic")) selection.audio_topic = args["--audio-topic"];
    if (args.count("--world-frame")) selection.world_frame = args["--world-frame"];
    if (args.count("--head-frame")) selection.head_frame = args["--head-frame"];
    if (args.count("--max-tf-gap")) {
      const std::string& v = args["--max-tf-gap"];
      char* end = nullptr;
      selection.max_tf_gap = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(selection.max_tf_gap > 0.0))
        throw std::runtime_error("--max-tf-gap needs a duration in s > 0, got '" + v + "'");
    }
    binloc::BagRecording bag = binloc::readBagRecording(args["--bag"], selection);
    return {std::move(bag.audio), std::move(bag.trajectory), args["--bag"] + ": " + selection.audio_topic,
            args["--bag"] + ": tf " + selection.world_frame + " -> " + selection.head_frame};
  }
  binloc::AudioBuffer audio = binloc::readWav(args["--wav"]);
  if (audio.channels != 2)
    throw std::runtime_error(args["--wav"] + ": has " + std::to_string(audio.channels) +
                             " channel(s); binloc_replay needs 2 (0 = left ear, 1 = right ear)");
  return {std::move(audio), binloc::readTrajectoryCsv(args["--trajectory"]), args["--wav"], args["--trajectory"]};
}

// One line for stderr: how much bad data was skipped, so that an offline user sees it.
std::string summary(const binloc::OfflinePipeline& pipeline) {
  const binloc::RefusedWindows& refused = pipeline.refusedWindows();
  const binloc::FilterHealth& h = pipeline.filter().health();
  std::ostringstream s;
  s << "binloc_replay: " << pipeline.windows() << " windows; refused " << refused.nonfinite << " with NaN/Inf samples, "
    << refused.silent << " silent; filter health: invalid_likelihood_points " << h.invalid_likelihood_points
    << ", rejected_components " << h.rejected_components << ", rejected_motions " << h.rejected_motions
    << ", failed_innovations " << h.failed_innovations << ", failed_downdates " << h.failed_downdates
    << ", dropped_hypotheses " << h.dropped_hypotheses << ", skipped_updates " << h.skipped_updates << ", resets "
    << h.resets << "; outlier_windows " << h.outlier_windows << ", reinitialisations " << h.reinitialisations;
  return s.str();
}

int run(int argc, char** argv) {
  auto args = parseArguments(argc, argv);
  const binloc::PipelineParams params =
      args.count("--params") ? binloc::pipelineParamsFromYaml(args["--params"]) : binloc::PipelineParams{};
  const Recording recording = readRecording(args);
  const binloc::AudioBuffer& audio = recording.audio;
  const binloc::Trajectory& trajectory = recording.trajectory;
  // The HRIRs are brought to the recording's rate (libmysofa), not the recording to theirs:
  // a few hundred short responses instead of minutes of audio through a sinc resampler.
  const binloc::HrtfSet hrtf = binloc::HrtfSet::load(args.count("--hrtf") ? args["--hrtf"] : binloc::kDefaultSofaPath,
                                                     1.0, audio.sample_rate, params.likelihood.elevationsDeg());

  binloc::OfflinePipeline pipeline(hrtf, params);
  const size_t windows = audio.frames() / pipeline.windowFrames();
  if (windows == 0) throw std::runtime_error(recording.audio_name + ": shorter than one analysis window");
  const std::string problem = binloc::checkTrajectory(trajectory, pipeline.stepTime(0), pipeline.stepTime(windows - 1));
  if (!problem.empty()) throw std::runtime_error(recording.trajectory_name + ": " + problem);

  std::ofstream out(args["--out"]);
  if (!out) throw std::runtime_error(args["--out"] + ": cannot write");
  out.precision(std::numeric_limits<double>::max_digits10);  // lossless: the posterior covariances are thin
  out << binloc::kEstimateCsvHeader << '\n';
  // The trajectory's samples are what a bag would deliver as tf; the pipeline interpolates.
  for (size_t i = 0; i < trajectory.size(); ++i) pipeline.addPose(trajectory.time(i), trajectory.pose(i));
  pipeline.addAudio(audio.samples.data(), audio.frames());
  std::vector<binloc::EstimateRow> rows;
  rows.reserve(windows);
  pipeline.process(&rows);
  for (const auto& row : rows) binloc::writeEstimateRow(out, row);
  out.flush();
  if (!out) throw std::runtime_error(args["--out"] + ": write failed");
  std::cerr << summary(pipeline) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "binloc_replay: " << e.what() << "\n";
    return 1;
  }
}
