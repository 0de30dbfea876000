// AlsaCapture (ROS-free) against the fake sound card in this process: the producer thread feeds
// the test pattern, AlsaCapture reads it through alsa-lib and the binloc_fake plugin.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

#include "binloc_drivers/audio/alsa_capture.h"
#include "binloc_drivers/audio/fake_audio_device.h"
#include "binloc_drivers/audio/test_pattern.h"

using namespace binloc_drivers::audio;

namespace {

class Card {
 public:
  // lead_frames: how far ahead of the card's clock the producer writes (250 ms: a starved test
  // process does not make the card run dry).
  explicit Card(SampleFormat format = SampleFormat::kS16LE, uint32_t channels = 2, size_t lead_frames = 11025)
      : lead_(lead_frames) {
    FakeAudioConfig c;
    c.shm_name = name();
    c.format = format;
    c.channels = channels;
    device_ = std::make_unique<FakeAudioDevice>(c);
    feed();  // the ring holds data before anyone opens the card
    thread_ = std::thread([this] {
      while (!stop_) {
        feed();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
  }
  ~Card() {
    stop_ = true;
    thread_.join();
  }
  static std::string name() { return "/binloc_test_capture_" + std::to_string(getpid()); }
  static std::string pcm() { return "binloc_fake:SHM=" + name(); }
  FakeAudioDevice& device() { return *device_; }
  void pause(bool paused) { paused_ = paused; }

 private:
  void feed() {
    if (paused_) return;
    const size_t n = device_->framesDue(lead_);
    std::vector<unsigned char> buffer(n * device_->frameBytes());
    writePattern(device_->config().format, device_->config().channels, device_->writtenFrames(), n, buffer.data());
    device_->write(buffer.data(), n);
  }
  std::unique_ptr<FakeAudioDevice> device_;
  size_t lead_;
  std::atomic<bool> stop_{false}, paused_{false};
  std::thread thread_;
};

CaptureConfig config() {
  CaptureConfig c;
  c.device = Card::pcm();
  return c;
}

// Device frame of a stereo chunk's first sample, searched over the card's whole short life.
uint64_t locate(const std::vector<float>& chunk, const FakeAudioDevice& d) {
  uint64_t m = 0;
  EXPECT_TRUE(findPatternFrame(d.config().format, 2, chunk.data(), 4, 0, d.deviceFrame(), &m));
  return m;
}

std::atomic<bool> g_no_stop{false};

}  // namespace

TEST(AlsaCapture, ValidatesTheConfigurationWithoutADevice) {
  CaptureConfig c = config();
  EXPECT_EQ(AlsaCapture::validate(c), "");
  c.channel_map = {0, 2};
  EXPECT_NE(AlsaCapture::validate(c).find("channel_map entry 2 is not a device channel"), std::string::npos);
  c = config();
  c.chunk_frames = 0;
  EXPECT_NE(AlsaCapture::validate(c), "");
}

TEST(AlsaCapture, AMissingCardIsDeviceMissing) {
  AlsaCapture capture(config());  // no producer: no segment
  std::string why;
  EXPECT_EQ(capture.open(&why), AlsaCapture::OpenStatus::kDeviceMissing);
  EXPECT_NE(why.find("No such device"), std::string::npos) << why;
  EXPECT_FALSE(capture.isOpen());
}

TEST(AlsaCapture, UnsupportedParametersListWhatTheCardDoes) {
  Card card;
  std::string why;
  CaptureConfig c = config();
  c.rate = 48000;
  EXPECT_EQ(AlsaCapture(c).open(&why), AlsaCapture::OpenStatus::kUnsupported);
  EXPECT_NE(
      why.find("cannot capture a rate of 48000 Hz: it supports rates 44100-44100 Hz, 2-2 channels, formats S16_LE"),
      std::string::npos)
      << why;
  c = config();
  c.format = SampleFormat::kFloatLE;
  EXPECT_EQ(AlsaCapture(c).open(&why), AlsaCapture::OpenStatus::kUnsupported);
  EXPECT_NE(why.find("cannot capture format FLOAT_LE"), std::string::npos) << why;
  c = config();
  c.chunk_frames = 12000;  // two chunks do not fit in the largest buffer (a quarter of the ring)
  EXPECT_EQ(AlsaCapture(c).open(&why), AlsaCapture::OpenStatus::kUnsupported);
  EXPECT_NE(why.find("less than two chunks of 12000"), std::string::npos) << why;
}

TEST(AlsaCapture, ChannelMapReordersAndSelectsDeviceChannels) {
  Card card(SampleFormat::kS32LE, 4);
  CaptureConfig c = config();
  c.format = SampleFormat::kS32LE;
  c.channels = 4;
  c.channel_map = {3, 1};
  AlsaCapture capture(c);
  std::string why;
  ASSERT_EQ(capture.open(&why), AlsaCapture::OpenStatus::kOk) << why;
  ASSERT_EQ(capture.outputChannels(), 2u);
  std::vector<float> chunk(441 * 2);
  ChunkInfo info;
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(capture.read(chunk.data(), &info, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
  // Published channel 0 is device channel 3: find the device frame from it alone.
  uint64_t m = 0;
  for (; m <= card.device().deviceFrame(); ++m) {
    if (chunk[0] == patternValue(SampleFormat::kS32LE, m, 3) &&
        chunk[2] == patternValue(SampleFormat::kS32LE, m + 1, 3))
      break;
  }
  for (size_t f = 0; f < 441; ++f) {
    ASSERT_EQ(chunk[2 * f], patternValue(SampleFormat::kS32LE, m + f, 3));
    ASSERT_EQ(chunk[2 * f + 1], patternValue(SampleFormat::kS32LE, m + f, 1));
  }
  EXPECT_EQ(info.first_index, 882u);
}

TEST(AlsaCapture, AnOverrunIsCountedAndTheIndexSkipsTheLostFrames) {
  Card card;
  AlsaCapture capture(config());
  std::string why;
  ASSERT_EQ(capture.open(&why), AlsaCapture::OpenStatus::kOk) << why;
  std::vector<float> chunk(441 * 2);
  ChunkInfo before, after;
  for (int i = 0; i < 5; ++i)
    ASSERT_EQ(capture.read(chunk.data(), &before, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
  const uint64_t m_before = locate(chunk, card.device());
  card.device().stall(0.25);  // longer than the 80 ms buffer
  ASSERT_EQ(capture.read(chunk.data(), &after, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk) << why;
  EXPECT_EQ(capture.overruns(), 1u);
  EXPECT_EQ(after.discontinuities, 1u);
  const uint64_t m_after = locate(chunk, card.device());
  const int64_t true_gap = static_cast<int64_t>(m_after - m_before);
  const int64_t index_gap = static_cast<int64_t>(after.first_index - before.first_index);
  EXPECT_GT(true_gap, 0.25 * 44100 - 441);
  EXPECT_LE(std::llabs(index_gap - true_gap), 1) << "true " << true_gap << " index " << index_gap;
  // Clean again: the next chunk follows on exactly.
  ChunkInfo next;
  ASSERT_EQ(capture.read(chunk.data(), &next, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
  EXPECT_EQ(next.first_index, after.first_index + 441);
  EXPECT_EQ(locate(chunk, card.device()), m_after + 441);
}

// A gap (the producer stops feeding) is what a real card gives when its source falls silent:
// zeros, with the index running on and no discontinuity; the card counts the frames it lacked.
TEST(AlsaCapture, AGapComesOutAsSilenceWithoutADiscontinuity) {
  Card card(SampleFormat::kS16LE, 2, 882);  // 20 ms ahead
  AlsaCapture capture(config());
  std::string why;
  ASSERT_EQ(capture.open(&why), AlsaCapture::OpenStatus::kOk) << why;
  std::vector<float> chunk(441 * 2);
  ChunkInfo first, info;
  ASSERT_EQ(capture.read(chunk.data(), &first, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
  card.pause(true);
  size_t silent_chunks = 0;
  for (int i = 1; i <= 10; ++i) {  // 100 ms; the ring held 20 ms ahead
    ASSERT_EQ(capture.read(chunk.data(), &info, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
    EXPECT_EQ(info.first_index, first.first_index + 441u * i);
    silent_chunks += std::all_of(chunk.begin(), chunk.end(), [](float v) { return v == 0.0f; });
  }
  card.pause(false);
  EXPECT_GE(silent_chunks, 6u);
  EXPECT_GT(card.device().underrunFrames(), 6u * 441);
  // The producer comes back (it resumes at the card's clock): sound again within 0.5 s.
  bool sound = false;
  for (int i = 0; i < 50 && !sound; ++i) {
    ASSERT_EQ(capture.read(chunk.data(), &info, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
    sound = !std::all_of(chunk.begin(), chunk.end(), [](float v) { return v == 0.0f; });
  }
  EXPECT_TRUE(sound);
  EXPECT_EQ(info.discontinuities, 0u);
}

TEST(AlsaCapture, ASuspendIsResumedAndCountedOnce) {
  Card card;
  AlsaCapture capture(config());
  std::string why;
  ASSERT_EQ(capture.open(&why), AlsaCapture::OpenStatus::kOk) << why;
  std::vector<float> chunk(441 * 2);
  ChunkInfo info;
  ASSERT_EQ(capture.read(chunk.data(), &info, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
  card.device().suspend(0.25);
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(capture.read(chunk.data(), &info, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
  EXPECT_EQ(capture.suspends(), 1u);
  EXPECT_EQ(capture.overruns(), 0u);
  EXPECT_GT(info.first_index, 3u * 441 + 0.2 * 44100);  // the suspension's frames are skipped
}

TEST(AlsaCapture, AnUnpluggedCardIsALostDeviceAndAStopRequestIsHonoured) {
  auto card = std::make_unique<Card>();
  AlsaCapture capture(config());
  std::string why;
  ASSERT_EQ(capture.open(&why), AlsaCapture::OpenStatus::kOk) << why;
  std::vector<float> chunk(441 * 2);
  ChunkInfo info;
  ASSERT_EQ(capture.read(chunk.data(), &info, g_no_stop, &why), AlsaCapture::ReadStatus::kChunk);
  card.reset();
  EXPECT_EQ(capture.read(chunk.data(), &info, g_no_stop, &why), AlsaCapture::ReadStatus::kDeviceLost);
  EXPECT_NE(why.find("No such device"), std::string::npos) << why;
  card = std::make_unique<Card>();
  ASSERT_EQ(capture.open(&why), AlsaCapture::OpenStatus::kOk) << why;
  EXPECT_EQ(capture.reopens(), 1u);
  std::atomic<bool> stop{true};
  EXPECT_EQ(capture.read(chunk.data(), &info, stop, &why), AlsaCapture::ReadStatus::kStopped);
}

int main(int argc, char** argv) {
  // The generated configuration of the fake card (the user's ~/.asoundrc stays out of it).
  setenv("ALSA_CONFIG_PATH", BINLOC_TEST_ALSA_CONFIG, 1);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
