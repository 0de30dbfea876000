// Runs the binloc_azimuth executable on a rendered recording and on malformed inputs.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/io/resample.h"
#include "binloc/io/wav.h"
#include "binloc/render/binaural_renderer.h"

namespace binloc {
namespace {

struct CliRun {
  int status;
  std::string output;  // stdout and stderr
};

CliRun runCli(const std::string& args) {
  const std::string cmd = std::string(BINLOC_AZIMUTH_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

const std::string kDir = "/tmp/binloc_test_cli_";

// A source at +40 deg (left front) rendered at 20 dB, written as int16 at 48 kHz so that the
// CLI must also resample; the rows must find it (or its mirror at 140 deg).
TEST(BinlocAzimuthCli, LocalisesARenderedRecording) {
  const HrtfSet hrtf = HrtfSet::load();
  const double fs = hrtf.sampleRate();
  BinauralRenderer ren(hrtf, fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 4));
  AudioBuffer audio;
  audio.sample_rate = fs;
  audio.channels = 2;
  audio.samples.resize(2 * 22050);
  const Eigen::Vector2d p(1.5 * std::cos(deg2rad(40)), 1.5 * std::sin(deg2rad(40)));
  ren.render(p, p, audio.samples.data(), 22050);
  const std::string wav = kDir + "rendered.wav", csv = kDir + "rendered.csv";
  writeWav(wav, resample(audio, 48000.0), WavFormat::kInt16);

  const CliRun run = runCli("--wav " + wav + " --out " + csv);
  ASSERT_EQ(run.status, 0) << run.output;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,azimuth_deg,peak2_deg,active,statistic");
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string t, az, peak2, active, stat;
    std::getline(ss, t, ',');
    std::getline(ss, az, ',');
    std::getline(ss, peak2, ',');
    std::getline(ss, active, ',');
    std::getline(ss, stat, ',');
    ++rows;
    EXPECT_NEAR(std::stod(t), 0.05 * rows, 1e-3);
    const double a = std::stod(az);
    EXPECT_LT(std::min(std::abs(a - 40.0), std::abs(a - 140.0)), 2.0) << line;
    EXPECT_EQ(active, "1") << line;
    EXPECT_GT(std::stod(stat), 0.0);
    EXPECT_FALSE(peak2.empty());
  }
  EXPECT_EQ(rows, 10);  // 0.5 s at 50 ms per window
  std::remove(wav.c_str());
  std::remove(csv.c_str());
}

void expectFailure(const std::string& args, const std::string& what, int status = 1) {
  const CliRun run = runCli(args);
  EXPECT_EQ(run.status, status) << args << ": " << run.output;
  EXPECT_NE(run.output.find(what), std::string::npos) << args << ": " << run.output;
}

TEST(BinlocAzimuthCli, BadInputGivesAOneLineReasonAndNonZeroExit) {
  const std::string out = kDir + "out.csv";
  expectFailure("--wav " + kDir + "missing.wav --out " + out, "cannot open");
  const std::string text = kDir + "text.wav";
  std::ofstream(text) << "not audio\n";
  expectFailure("--wav " + text + " --out " + out, "not a");

  AudioBuffer mono;
  mono.sample_rate = 44100;
  mono.channels = 1;
  mono.samples.assign(4410, 0.1f);
  const std::string mono_wav = kDir + "mono.wav";
  writeWav(mono_wav, mono);
  expectFailure("--wav " + mono_wav + " --out " + out, "need 2 channels");

  AudioBuffer empty;
  empty.sample_rate = 44100;
  empty.channels = 2;
  const std::string empty_wav = kDir + "empty.wav";
  writeWav(empty_wav, empty);
  expectFailure("--wav " + empty_wav + " --out " + out, "no samples");

  AudioBuffer stereo = mono;
  stereo.channels = 2;
  const std::string stereo_wav = kDir + "stereo.wav";
  writeWav(stereo_wav, stereo);
  expectFailure("--wav " + stereo_wav + " --out " + out + " --hrtf " + text, "cannot read SOFA");

  const std::string params = kDir + "params.yaml";
  std::ofstream(params) << "likelihood:\n  band_low_hz: 500\n  bandhigh_hz: 1500\n";
  expectFailure("--wav " + stereo_wav + " --out " + out + " --params " + params, "unknown key 'bandhigh_hz'");

  expectFailure("--wav " + stereo_wav, "--out is required", 2);
  expectFailure("--wav " + stereo_wav + " --out " + out + " --bogus 1", "--bogus", 2);
  for (const std::string& f : {text, mono_wav, empty_wav, stereo_wav, params, out}) std::remove(f.c_str());
}

}  // namespace
}  // namespace binloc
