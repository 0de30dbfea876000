#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "binloc/io/wav.h"

namespace binloc {
namespace {

std::string tmpPath(const std::string& name) { return "/tmp/binloc_test_io_" + name; }

AudioBuffer ramp(int channels, size_t frames) {
  AudioBuffer a;
  a.sample_rate = 16000;
  a.channels = channels;
  for (size_t i = 0; i < frames * channels; ++i) a.samples.push_back(0.9f * std::sin(0.01f * i));
  return a;
}

class WavRoundTrip : public ::testing::TestWithParam<std::pair<WavFormat, double>> {};

TEST_P(WavRoundTrip, KeepsSamplesWithinQuantisation) {
  const auto [format, tolerance] = GetParam();
  const AudioBuffer in = ramp(2, 1000);
  const std::string path = tmpPath("roundtrip.wav");
  writeWav(path, in, format);
  const AudioBuffer out = readWav(path);
  EXPECT_EQ(out.channels, 2);
  EXPECT_DOUBLE_EQ(out.sample_rate, 16000);
  ASSERT_EQ(out.frames(), 1000u);
  for (size_t i = 0; i < in.samples.size(); ++i) EXPECT_NEAR(out.samples[i], in.samples[i], tolerance);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Formats, WavRoundTrip,
                         ::testing::Values(std::make_pair(WavFormat::kInt16, 1.0 / 32768),
                                           std::make_pair(WavFormat::kInt32, 1e-7),
                                           std::make_pair(WavFormat::kFloat32, 0.0)));

void expectErrorContaining(const std::string& path, const std::string& what) {
  try {
    readWav(path);
    FAIL() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

TEST(ReadWav, MissingFileNamesTheFile) { expectErrorContaining(tmpPath("does_not_exist.wav"), "cannot open"); }

TEST(ReadWav, TextFileIsNotAWav) {
  const std::string path = tmpPath("text.wav");
  std::ofstream(path) << "this is not audio\n";
  expectErrorContaining(path, "not a");
  std::remove(path.c_str());
}

TEST(ReadWav, EmptyWavIsAnError) {
  const std::string path = tmpPath("empty.wav");
  AudioBuffer empty;
  empty.sample_rate = 8000;
  empty.channels = 2;
  writeWav(path, empty, WavFormat::kInt16);
  expectErrorContaining(path, "no samples");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace binloc
