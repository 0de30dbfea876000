// binloc_replay --wav IN.wav --trajectory TRAJ.csv --out EST.csv [--hrtf FILE.sofa] [--params FILE.yaml]
// binloc_replay --bag IN.bag --out EST.csv [--audio-topic T] [--world-frame F] [--head-frame F] [--max-tf-gap S] [...]
// binloc_replay --bag IN.bag --export-wav OUT.wav --export-trajectory TRAJ.csv
// Stage 1 and stage 2 offline on a binaural recording and the head's trajectory in the world
// (design.md section 6), from a WAV file and a TRAJ.csv or from a bag's audio and tf
// (bag_recording.h); both go through the same checks and the same OfflinePipeline. The two
// inputs as read can be exported (float32 WAV, lossless TRAJ.csv): replayed with --wav and
// --trajectory they give the same estimates. Bad input exits 1 with a one-line reason on stderr.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "binloc/filter/filter_health.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/io/cli.h"
#include "binloc/io/wav.h"
#include "binloc/likelihood/clipping.h"
#include "binloc/replay/offline_pipeline.h"
#include "binloc/replay/trajectory.h"
#include "bag_recording.h"

namespace {

struct Options {
  std::string wav, trajectory, bag, out, hrtf = binloc::kDefaultSofaPath, params, export_wav, export_trajectory;
  binloc::BagSelection selection;
};

// The two inputs, with the names their problems are reported under.
struct Recording {
  binloc::AudioBuffer audio;
  binloc::Trajectory trajectory;
  std::string audio_name, trajectory_name;
};

Recording readRecording(const Options& o) {
  if (!o.bag.empty()) {
    binloc::BagRecording bag = binloc::readBagRecording(o.bag, o.selection);
    return {std::move(bag.audio), std::move(bag.trajectory), o.bag + ": " + o.selection.audio_topic,
            o.bag + ": tf " + o.selection.world_frame + " -> " + o.selection.head_frame};
  }
  binloc::AudioBuffer audio = binloc::readWav(o.wav);
  if (audio.channels != 2)
    throw std::runtime_error(o.wav + ": has " + std::to_string(audio.channels) +
                             " channel(s); binloc_replay needs 2 (0 = left ear, 1 = right ear)");
  return {std::move(audio), binloc::readTrajectoryCsv(o.trajectory), o.wav, o.trajectory};
}

// One line for stderr: how much bad data was skipped, so that an offline user sees it.
std::string summary(const binloc::OfflinePipeline& pipeline, const binloc::AudioBuffer& audio) {
  const binloc::RefusedWindows& refused = pipeline.refusedWindows();
  const binloc::FilterHealth& h = pipeline.filter().health();
  const auto clipped = std::count_if(audio.samples.begin(), audio.samples.end(), binloc::isClipped);
  std::ostringstream s;
  s << "binloc_replay: " << pipeline.windows() << " windows; refused " << refused.nonfinite << " with NaN/Inf samples, "
    << refused.clipped << " clipped, " << refused.silent << " silent; " << clipped << " clipped samples ("
    << 100.0 * static_cast<double>(clipped) / static_cast<double>(std::max<size_t>(1, audio.samples.size()))
    << " %); filter health: invalid_likelihood_points " << h.invalid_likelihood_points << ", rejected_components "
    << h.rejected_components << ", rejected_motions " << h.rejected_motions << ", failed_innovations "
    << h.failed_innovations << ", failed_downdates " << h.failed_downdates << ", dropped_hypotheses "
    << h.dropped_hypotheses << ", skipped_updates " << h.skipped_updates << ", resets " << h.resets
    << "; outlier_windows " << h.outlier_windows << ", reinitialisations " << h.reinitialisations;
  return s.str();
}

void replay(const Options& o, const Recording& recording) {
  const binloc::PipelineParams params =
      o.params.empty() ? binloc::PipelineParams{} : binloc::pipelineParamsFromYaml(o.params);
  const binloc::AudioBuffer& audio = recording.audio;
  const binloc::Trajectory& trajectory = recording.trajectory;
  // The HRIRs are brought to the recording's rate (libmysofa), not the recording to theirs:
  // a few hundred short responses instead of minutes of audio through a sinc resampler.
  const binloc::HrtfSet hrtf = binloc::HrtfSet::load(o.hrtf, 1.0, audio.sample_rate, params.likelihood.elevationsDeg());

  binloc::OfflinePipeline pipeline(hrtf, params);
  const size_t windows = audio.frames() / pipeline.windowFrames();
  if (windows == 0) throw std::runtime_error(recording.audio_name + ": shorter than one analysis window");
  const std::string problem = binloc::checkTrajectory(trajectory, pipeline.stepTime(0), pipeline.stepTime(windows - 1));
  if (!problem.empty()) throw std::runtime_error(recording.trajectory_name + ": " + problem);

  std::ofstream out(o.out);
  if (!out) throw std::runtime_error(o.out + ": cannot write");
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
  if (!out) throw std::runtime_error(o.out + ": write failed");
  std::cerr << summary(pipeline, audio) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = binloc::cli;
  Options o;
  CLI::App app{
      "Stages 1 and 2 offline on a binaural recording and the head's trajectory in the world: a WAV file "
      "(channel 0 = left ear) and a TRAJ.csv (t,x,y,yaw: the head in the world, s from the first sample, m, m, "
      "rad, at least 20 Hz), or a bag's audio and tf. The line on stderr at the end counts the windows refused "
      "(NaN/Inf, clipped, silent), the clipped samples and the filter's health counts.",
      "binloc_replay"};
  cli::setUp(&app, BINLOC_VERSION);
  app.add_option("--wav", o.wav, "the recording, 2 channels, any rate");
  app.add_option("--trajectory", o.trajectory, "TRAJ.csv of the head in the world (with --wav)");
  auto* bag = app.add_option("--bag", o.bag, "a bag instead of --wav and --trajectory (audio and tf)")
                  ->excludes(app.get_option("--wav"))
                  ->excludes(app.get_option("--trajectory"));
  app.add_option("--audio-topic", o.selection.audio_topic, "the bag's binloc_msgs/BinauralAudio topic")->needs(bag);
  app.add_option("--world-frame", o.selection.world_frame, "the bag's fixed tf frame")->needs(bag);
  app.add_option("--head-frame", o.selection.head_frame, "the bag's tf frame of the microphones")->needs(bag);
  app.add_option("--max-tf-gap", o.selection.max_tf_gap,
                 "s: the longest a moving tf link may go without a transform during the audio")
      ->check(CLI::PositiveNumber)
      ->needs(bag);
  app.add_option("--out", o.out, "EST.csv to write: one row per filter step");
  app.add_option("--hrtf", o.hrtf, "the HRTF (SOFA), brought to the recording's rate");
  app.add_option("--params", o.params, "parameter file (sections likelihood, filter, controller)");
  app.add_option("--export-wav", o.export_wav, "write the recording as read (float32 WAV, the ears as channels 0, 1)");
  app.add_option("--export-trajectory", o.export_trajectory,
                 "write the head's trajectory as read (TRAJ.csv, lossless; from a bag: tf sampled every 10 ms)");
  app.footer(std::string("Writes EST.csv (--out) with the header\n  ") + binloc::kEstimateCsvHeader +
             "\none row per filter step: t (s, the window's centre), the moment-matched posterior of the source "
             "in the head frame (m, m^2), its entropy (nats), the number of hypotheses, the estimate in the "
             "world (m); empty fields before the filter is initialised.\n" +
             cli::exitStatuses("unreadable or inconsistent recording, trajectory, bag or parameter file"));
  if (const int status = cli::parse(&app, argc, argv); status >= 0) return status;
  const bool exporting = !o.export_wav.empty() || !o.export_trajectory.empty();
  std::string usage;
  if (o.bag.empty() && (o.wav.empty() || o.trajectory.empty())) usage = "give --bag, or --wav and --trajectory";
  if (usage.empty() && o.out.empty() && !exporting) usage = "give --out (or --export-wav / --export-trajectory)";
  if (!usage.empty()) return cli::usageError(app, usage);
  try {
    const Recording recording = readRecording(o);
    if (!o.export_wav.empty()) binloc::writeWav(o.export_wav, recording.audio, binloc::WavFormat::kFloat32);
    if (!o.export_trajectory.empty()) binloc::writeTrajectoryCsv(o.export_trajectory, recording.trajectory);
    if (!o.out.empty()) replay(o, recording);
    return cli::kOk;
  } catch (const std::exception& e) {
    std::cerr << "binloc_replay: " << e.what() << "\n";
    return cli::kBadInput;
  }
}
