// binloc_replay end to end on a rendered recording written as a 48 kHz int16 WAV (the tool
// brings the 44.1 kHz HRTF to that rate), and its error paths: each exits non-zero with one line.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <fstream>
#include <sstream>

#include "binloc/rt/angles.h"
#include "binloc/common/gaussian_mixture.h"
#include "binloc/io/resample.h"
#include "binloc/io/wav.h"
#include "binloc/likelihood/clipping.h"
#include "../hrtf/edited_sofa.h"
#include "recording.h"

using namespace binloc;

namespace {

const std::string kDir = ::testing::TempDir();
const Eigen::Vector2d kSource(1.2, 1.6);

struct Result {
  int status;
  std::string err;
};

Result replay(const std::string& args) {
  const std::string err = kDir + "replay_stderr.txt";
  const int rc = std::system((std::string(BINLOC_REPLAY_EXE) + " " + args + " 2> " + err).c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, s.str()};
}

void writeTrajectory(const std::string& path, const std::vector<std::array<double, 4>>& rows) {
  std::ofstream out(path);
  out.precision(10);
  out << "t,x,y,yaw\n";
  for (const auto& r : rows) out << r[0] << ',' << r[1] << ',' << r[2] << ',' << r[3] << '\n';
}

std::vector<std::array<double, 4>> rowsOf(const Trajectory& tr) {
  std::vector<std::array<double, 4>> rows;
  for (size_t i = 0; i < tr.size(); ++i)
    rows.push_back({tr.time(i), tr.pose(i).x, tr.pose(i).y, wrapAngle(tr.pose(i).yaw)});
  return rows;
}

// A 3 s recording, the head turning at 30 deg/s, as a 48 kHz int16 WAV and a 50 Hz TRAJ.csv.
struct Files {
  std::string wav = kDir + "replay_in.wav", trajectory = kDir + "replay_traj.csv";
  std::vector<std::array<double, 4>> rows;
  double duration = 3.0;
  Files() {
    const auto rec =
        binloc::testing::renderRecording(kSource, binloc::testing::turningHead(deg2rad(30.0)), duration, 31);
    writeWav(wav, resample(rec.audio, 48000.0), WavFormat::kInt16);
    rows = rowsOf(rec.trajectory);
    writeTrajectory(trajectory, rows);
  }
};

const Files& files() {
  static const Files f;
  return f;
}

// The rows of EST.csv after its header, each field as text.
std::vector<std::vector<std::string>> estimateRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) fields.push_back(field);
    fields.resize(10);  // getline drops a trailing empty field
    rows.push_back(fields);
  }
  return rows;
}

bool oneLine(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

}  // namespace

TEST(ReplayCli, WritesOneRowPerFilterStep) {
  const std::string out = kDir + "replay_est.csv";
  const Result r = replay("--wav " + files().wav + " --trajectory " + files().trajectory + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,x_head,y_head,cov_xx,cov_xy,cov_yy,entropy,hypotheses,x_world,y_world");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) v.push_back(std::stod(field));
    ASSERT_EQ(v.size(), 10u) << line;
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), 60u);  // 3 s of 50 ms windows
  EXPECT_NEAR(rows[0][0], 0.025, 1e-9);
  EXPECT_NEAR(rows[1][0] - rows[0][0], 0.05, 1e-9);
  const auto& last = rows.back();
  // Head turned by 87 deg: the world azimuth is right, and the covariance and entropy agree.
  EXPECT_LT(std::abs(angleDiff(std::atan2(last[9], last[8]), std::atan2(kSource.y(), kSource.x()))), deg2rad(2.0));
  Eigen::Matrix2d cov;
  cov << last[3], last[4], last[4], last[5];
  EXPECT_NEAR(last[6], entropy(cov), 1e-9);
  EXPECT_GE(last[7], 1.0);
}

// A 16 kHz recording (a common card rate, below the HRTF's 44.1 kHz): the frames in seconds
// fit its 800-frame windows and the final estimate is as good as at 48 kHz.
TEST(ReplayCli, ReplaysA16kHzRecording) {
  const std::string wav = kDir + "replay_16k.wav", out = kDir + "replay_est_16k.csv";
  writeWav(wav, resample(readWav(files().wav), 16000.0), WavFormat::kInt16);
  const Result r = replay("--wav " + wav + " --trajectory " + files().trajectory + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = estimateRows(out);
  ASSERT_EQ(rows.size(), 60u);  // 3 s of 50 ms windows
  const auto& last = rows.back();
  ASSERT_FALSE(last[8].empty());
  EXPECT_LT(
      std::abs(angleDiff(std::atan2(std::stod(last[9]), std::stod(last[8])), std::atan2(kSource.y(), kSource.x()))),
      deg2rad(2.0));
}

// The recording amplified until 60 % of its samples are clipped (a card driven into its rails):
// every window is refused as clipped, the filter never starts, and stderr says so with the share
// of clipped samples. (With likelihood.max_clipped_fraction 1 this one ends 1.7 deg off: hard
// clipping keeps the zero crossings and so much of the interaural phase, but not the level
// difference; the 60 %-clipped recording ended 62 deg off, with no word.)
TEST(ReplayCli, RefusesAMostlyClippedRecordingAndSaysSo) {
  AudioBuffer audio = readWav(files().wav);
  std::vector<float> magnitude(audio.samples.size());
  std::transform(audio.samples.begin(), audio.samples.end(), magnitude.begin(), [](float x) { return std::abs(x); });
  std::nth_element(magnitude.begin(), magnitude.begin() + magnitude.size() * 2 / 5, magnitude.end());
  const float gain = kClipLevel / magnitude[magnitude.size() * 2 / 5];
  for (float& x : audio.samples) x = std::clamp(gain * x, -1.0f, 1.0f);
  const auto clipped =
      std::count_if(audio.samples.begin(), audio.samples.end(), [](float x) { return std::abs(x) >= kClipLevel; });
  ASSERT_NEAR(static_cast<double>(clipped) / static_cast<double>(audio.samples.size()), 0.6, 1e-3);
  const std::string wav = kDir + "replay_clipped.wav", out = kDir + "replay_est_clipped.csv";
  writeWav(wav, audio, WavFormat::kFloat32);
  const Result r = replay("--wav " + wav + " --trajectory " + files().trajectory + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("60 windows; refused 0 with NaN/Inf samples, 60 clipped, 0 silent; " + std::to_string(clipped) +
                       " clipped samples (6"),
            std::string::npos)
      << r.err;
  const auto rows = estimateRows(out);
  ASSERT_EQ(rows.size(), 60u);
  for (const auto& row : rows)
    for (size_t f = 1; f < row.size(); ++f) EXPECT_TRUE(row[f].empty()) << "t = " << row[0];
}

// Another head's SOFA file through --hrtf: no horizontal ring (the KEMAR's moved to the pole:
// the tool blends it from the rings at +-10 deg), measured at 1 m, at 44.1 kHz for a 48 kHz
// recording. The replay runs and ends within 3 deg of the source, as with the file itself.
TEST(ReplayCli, AnotherHeadsSofaFileWorksEndToEnd) {
  const std::string sofa = kDir + "replay_other_head.sofa", out = kDir + "replay_est_other_head.csv";
  if (!binloc::testing::editedKemar(sofa,
                                    "p = f['SourcePosition']; a = p[:]; a[abs(a[:, 1]) < 0.1, 1] = 90; "
                                    "a[:, 2] = 1.0; p[...] = a"))
    GTEST_SKIP() << "no h5py";
  const Result r =
      replay("--wav " + files().wav + " --trajectory " + files().trajectory + " --out " + out + " --hrtf " + sofa);
  std::remove(sofa.c_str());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  std::vector<double> v;
  std::stringstream s(last);
  std::string field;
  while (std::getline(s, field, ',')) v.push_back(std::stod(field));
  ASSERT_EQ(v.size(), 10u) << last;
  EXPECT_LT(std::abs(angleDiff(std::atan2(v[9], v[8]), std::atan2(kSource.y(), kSource.x()))), deg2rad(3.0));
}

TEST(ReplayCli, EmptyFieldsBeforeInitialisation) {
  // The first half second digitally silent: no estimate yet, so the rows hold the time only.
  AudioBuffer audio = readWav(files().wav);
  std::fill(audio.samples.begin(), audio.samples.begin() + 2 * 24000, 0.0f);
  const std::string wav = kDir + "replay_silent_start.wav", out = kDir + "replay_est_silent.csv";
  writeWav(wav, audio, WavFormat::kFloat32);
  const Result r = replay("--wav " + wav + " --trajectory " + files().trajectory + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "0.025,,,,,,,,,");
}

TEST(ReplayCli, SkipsBadNumbersAndSaysSo) {
  // A float32 WAV with NaN in windows 5 and 6, Inf in window 20, digital silence in windows 30
  // to 32 (2400-frame windows at 48 kHz): those six are refused and counted on stderr, the
  // filter (which never sees them) counts no fault, and every EST.csv value stays finite.
  AudioBuffer audio = readWav(files().wav);
  ASSERT_EQ(audio.sample_rate, 48000.0);
  const size_t w = 2400;
  audio.samples[2 * (5 * w + 100)] = std::numeric_limits<float>::quiet_NaN();
  audio.samples[2 * (6 * w + w - 1) + 1] = std::numeric_limits<float>::quiet_NaN();
  audio.samples[2 * (20 * w) + 1] = -std::numeric_limits<float>::infinity();
  std::fill(audio.samples.begin() + 2 * 30 * w, audio.samples.begin() + 2 * 33 * w, 0.0f);
  const std::string wav = kDir + "replay_bad_numbers.wav", out = kDir + "replay_est_bad_numbers.csv";
  writeWav(wav, audio, WavFormat::kFloat32);
  ASSERT_TRUE(std::isnan(readWav(wav).samples[2 * (5 * w + 100)]));  // the file holds the NaN
  const Result r = replay("--wav " + wav + " --trajectory " + files().trajectory + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err,
            "binloc_replay: 60 windows; refused 3 with NaN/Inf samples, 0 clipped, 3 silent; 0 clipped samples (0 %); "
            "filter health: "
            "invalid_likelihood_points 0, rejected_components 0, rejected_motions 0, failed_innovations 0, "
            "failed_downdates 0, dropped_hypotheses 0, skipped_updates 0, resets 0; outlier_windows 0, "
            "reinitialisations 0\n");
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  size_t rows = 0, values = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ','))
      if (!field.empty()) {
        EXPECT_TRUE(std::isfinite(std::stod(field))) << "row " << rows << ": " << line;
        ++values;
      }
  }
  EXPECT_EQ(rows, 60u);
  EXPECT_GT(values, 50u * 10u);  // initialised early: most rows hold all ten values
}

TEST(ReplayCli, RefusesAMonoWav) {
  AudioBuffer mono;
  mono.sample_rate = 44100.0;
  mono.channels = 1;
  mono.samples.assign(44100, 0.1f);
  const std::string wav = kDir + "replay_mono.wav";
  writeWav(wav, mono);
  const Result r = replay("--wav " + wav + " --trajectory " + files().trajectory + " --out " + kDir + "x.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(oneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("1 channel"), std::string::npos) << r.err;
}

TEST(ReplayCli, RefusesBadTrajectories) {
  const auto run = [&](const std::vector<std::array<double, 4>>& rows) {
    const std::string path = kDir + "replay_bad_traj.csv";
    writeTrajectory(path, rows);
    return replay("--wav " + files().wav + " --trajectory " + path + " --out " + kDir + "x.csv");
  };
  auto unsorted = files().rows;
  std::swap(unsorted[10], unsorted[11]);
  auto sparse = decltype(unsorted){};
  for (size_t i = 0; i < files().rows.size(); i += 5) sparse.push_back(files().rows[i]);  // 10 Hz
  auto shorter = files().rows;
  shorter.resize(shorter.size() / 2);
  for (const auto& [rows, reason] :
       {std::make_pair(unsorted, std::string("sorted")), std::make_pair(sparse, std::string("too sparse")),
        std::make_pair(shorter, std::string("shorter than the audio"))}) {
    const Result r = run(rows);
    EXPECT_NE(r.status, 0) << reason;
    EXPECT_TRUE(oneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  }
}

TEST(ReplayCli, RefusesBadArguments) {
  for (const std::string& args : {std::string(""), "--wav " + files().wav, "--wav " + files().wav + " --bogus 1",
                                  "--wav /nonexistent.wav --trajectory " + files().trajectory + " --out x.csv",
                                  "--wav " + files().wav + " --trajectory " + files().trajectory + " --out " + kDir +
                                      "x.csv --hrtf /nonexistent.sofa"}) {
    const Result r = replay(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_TRUE(oneLine(r.err)) << args << ": " << r.err;
  }
}

// Built without ROS (plain CMake) it has no bag reader: --bag is refused on one line naming the
// ROS build and the WAV route; the ROS build reads the file as a bag (a WAV here: not a bag).
TEST(ReplayCli, BagNamesTheRosBuildOnlyWhenBuiltWithoutRos) {
  const std::string out = kDir + "replay_bag_est.csv";
  std::remove(out.c_str());
  const Result r = replay("--bag " + files().wav + " --out " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(oneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find(files().wav), std::string::npos) << r.err;
  const bool names_ros_build = r.err.find("--bag needs the ROS build") != std::string::npos &&
                               r.err.find("--wav IN.wav --trajectory TRAJ.csv") != std::string::npos;
  EXPECT_EQ(names_ros_build, !BINLOC_REPLAY_READS_BAGS) << r.err;
  EXPECT_FALSE(std::ifstream(out).good()) << out << " written";
}
