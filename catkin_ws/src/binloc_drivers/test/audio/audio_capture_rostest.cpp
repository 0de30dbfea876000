// rostest node for AudioCaptureNodelet on the fake sound card. It owns the card's producer
// (FakeAudioDevice, feeding the test pattern in real time from a thread), so it knows which
// device frame every published sample is, and can stall, suspend and unplug the card.
// Private parameters: shm (the card's segment), format (S16_LE...), topic.
// Run one suite per .test file with --gtest_filter.
#include <binloc_msgs/BinauralAudio.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PointStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "binloc/rt/clock.h"
#include "binloc_drivers/audio/fake_audio_device.h"
#include "binloc_drivers/audio/fake_audio_ring.h"
#include "binloc_drivers/audio/test_pattern.h"

using namespace binloc_drivers::audio;
using Msg = binloc_msgs::BinauralAudio;

namespace {

std::string g_shm, g_topic;
SampleFormat g_format = SampleFormat::kS16LE;
constexpr uint32_t kRate = 44100, kChannels = 2;

// The producer: feeds the pattern 250 ms ahead of the card's clock, every 5 ms, so that a
// starved test process (2 busy cores) does not make the card run dry.
class Producer {
 public:
  Producer() {
    FakeAudioConfig c;
    c.shm_name = g_shm;
    c.format = g_format;
    c.rate = kRate;
    c.channels = kChannels;
    device_.reset(new FakeAudioDevice(c));
    thread_ = std::thread([this] {
      std::vector<unsigned char> buffer;
      while (!stop_) {
        const size_t n = device_->framesDue(11025);
        buffer.resize(n * device_->frameBytes());
        writePattern(g_format, kChannels, device_->writtenFrames(), n, buffer.data());
        device_->write(buffer.data(), n);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
  }
  ~Producer() {
    stop_ = true;
    thread_.join();
  }
  FakeAudioDevice& device() { return *device_; }

 private:
  std::unique_ptr<FakeAudioDevice> device_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class Recorder {
 public:
  explicit Recorder(ros::NodeHandle& nh) : sub_(nh.subscribe(g_topic, 1000, &Recorder::onAudio, this)) {}
  void onAudio(const binloc_msgs::BinauralAudioConstPtr& msg) {
    const int64_t mono = binloc::rt::monotonicNowNs();
    const ros::Time now = ros::Time::now();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!msgs_.empty() && msgs_.back()->xrun_count != msg->xrun_count) {
      printf("discontinuity %u -> %u at message %zu: index gap %lld frames\n", msgs_.back()->xrun_count,
             msg->xrun_count, msgs_.size(),
             static_cast<long long>(msg->first_sample_index - msgs_.back()->first_sample_index) - 441);
    }
    msgs_.push_back(msg);
    // The stamp in CLOCK_MONOTONIC, by the age it has on arrival.
    mono_stamps_.push_back(mono - static_cast<int64_t>((now - msg->header.stamp).toNSec()));
  }
  // Waits until `count` more messages than `from` have arrived; false on timeout.
  bool waitFor(size_t count, double timeout_s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < end) {
      if (size() >= count) return true;
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }
  size_t size() {
    std::lock_guard<std::mutex> lock(mutex_);
    return msgs_.size();
  }
  binloc_msgs::BinauralAudioConstPtr at(size_t i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return msgs_.at(i);
  }
  int64_t monoStamp(size_t i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return mono_stamps_.at(i);
  }

 private:
  std::mutex mutex_;
  std::vector<binloc_msgs::BinauralAudioConstPtr> msgs_;
  std::vector<int64_t> mono_stamps_;
  ros::Subscriber sub_;
};

// The device frame of message i's first sample, searched near where its stamp says it is.
uint64_t locate(Recorder& rec, size_t i, const FakeAudioDevice& device) {
  const auto msg = rec.at(i);
  const double t = (rec.monoStamp(i) - device.epochNs()) * 1e-9;
  const auto guess = static_cast<int64_t>(std::llround(t * kRate));
  const uint64_t lo = static_cast<uint64_t>(std::max<int64_t>(0, guess - 4410));
  uint64_t m = 0;
  EXPECT_TRUE(findPatternFrame(g_format, kChannels, msg->samples.data(), 8, lo, lo + 8820, &m))
      << "message " << i << " is not the test pattern near device frame " << guess;
  return m;
}

// Every sample of messages [begin, end) equals the pattern from device frame m of message
// `begin` on, the index runs without a gap and the discontinuity count stays put.
void expectContiguousAndExact(Recorder& rec, size_t begin, size_t end, uint64_t m) {
  const auto first = rec.at(begin);
  for (size_t i = begin; i < end; ++i) {
    const auto msg = rec.at(i);
    ASSERT_EQ(msg->channel_count, kChannels);
    ASSERT_EQ(msg->samples.size() % kChannels, 0u);
    ASSERT_EQ(msg->xrun_count, first->xrun_count) << "message " << i;
    const uint64_t offset = msg->first_sample_index - first->first_sample_index;
    if (i > begin) {
      const auto prev = rec.at(i - 1);
      ASSERT_EQ(msg->first_sample_index, prev->first_sample_index + prev->samples.size() / kChannels)
          << "message " << i;
    }
    for (size_t s = 0; s < msg->samples.size(); ++s) {
      // Exact: int16 / 32768 and float are exact, and the S32 path and patternValue both round
      // x / 2^31 to the nearest float once.
      ASSERT_EQ(msg->samples[s],
                patternValue(g_format, m + offset + s / kChannels, static_cast<uint32_t>(s % kChannels)))
          << "message " << i << " sample " << s;
    }
  }
}

// Stamps against the card's true clock: frame m is captured at epoch + m / rate.
void expectStampsOnTheCardsClock(Recorder& rec, size_t begin, size_t end, uint64_t m, const FakeAudioDevice& device) {
  std::vector<double> errors_ms;
  for (size_t i = begin; i < end; ++i) {
    const uint64_t frame = m + (rec.at(i)->first_sample_index - rec.at(begin)->first_sample_index);
    const double truth_ns = device.epochNs() + frame * 1e9 / kRate;
    errors_ms.push_back((rec.monoStamp(i) - truth_ns) * 1e-6);
  }
  std::sort(errors_ms.begin(), errors_ms.end());
  const double median = errors_ms[errors_ms.size() / 2];
  printf("stamp error vs. the card's clock over %zu chunks: min %.3f, median %.3f, max %.3f ms\n", errors_ms.size(),
         errors_ms.front(), median, errors_ms.back());
  // The stamp is good to a frame (23 us) plus the reading of two clocks; a preempted reader
  // (2 busy cores) can lose a few ms on single chunks, never on the median.
  EXPECT_LT(std::fabs(median), 0.2);
  EXPECT_LT(std::fabs(errors_ms[errors_ms.size() * 9 / 10]), 2.0);
}

class AudioCaptureFake : public ::testing::Test {
 protected:
  ros::NodeHandle nh_;
};

// One message after capture resumed past a discontinuity: index i with a larger xrun_count.
size_t firstAfterDiscontinuity(Recorder& rec, size_t from, uint32_t xruns_before) {
  for (size_t i = from; i < rec.size(); ++i) {
    if (rec.at(i)->xrun_count != xruns_before) return i;
  }
  return rec.size();
}

}  // namespace

TEST_F(AudioCaptureFake, BitExactContiguousAndStamped) {
  Producer producer;
  Recorder rec(nh_);
  ASSERT_TRUE(rec.waitFor(1, 15.0)) << "no audio on " << g_topic << " (the nodelet reopens the card with back-off)";
  ASSERT_TRUE(rec.waitFor(151, 5.0));  // 1.5 s
  const size_t begin = 1;              // the first message may have been read while the ring was filling
  const uint64_t m = locate(rec, begin, producer.device());
  EXPECT_EQ(rec.at(begin)->samples.size(), 441u * kChannels);
  EXPECT_EQ(rec.at(begin)->sample_rate, kRate);
  EXPECT_EQ(rec.at(begin)->channel_names, (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(rec.at(begin)->header.frame_id, "head");
  expectContiguousAndExact(rec, begin, 151, m);
  expectStampsOnTheCardsClock(rec, begin, 151, m, producer.device());
}

TEST_F(AudioCaptureFake, StallSuspendAndUnplugAreCountedThenCaptureIsCleanAgain) {
  auto producer = std::make_unique<Producer>();
  Recorder rec(nh_);
  ASSERT_TRUE(rec.waitFor(51, 15.0));
  const uint32_t x0 = rec.at(50)->xrun_count;

  // Stall: the card's clock stands still 0.3 s (> the 80 ms buffer), then jumps: one overrun.
  producer->device().stall(0.3);
  ASSERT_TRUE(rec.waitFor(rec.size() + 60, 5.0));
  size_t after = firstAfterDiscontinuity(rec, 50, x0);
  ASSERT_LT(after + 40, rec.size()) << "no xrun reported after the stall";
  EXPECT_EQ(rec.at(after)->xrun_count, x0 + 1);
  {
    const auto prev = rec.at(after - 1), next = rec.at(after);
    const uint64_t m_prev = locate(rec, after - 1, producer->device());
    const uint64_t m_next = locate(rec, after, producer->device());
    const int64_t true_gap = static_cast<int64_t>(m_next - m_prev) - 441;
    const int64_t index_gap = static_cast<int64_t>(next->first_sample_index - prev->first_sample_index) - 441;
    printf("stall: %lld frames lost, index gap %lld\n", static_cast<long long>(true_gap),
           static_cast<long long>(index_gap));
    EXPECT_GT(true_gap, 3528);                       // at least a buffer
    EXPECT_LE(std::llabs(index_gap - true_gap), 1);  // estimated from the stamps, to a frame
    expectContiguousAndExact(rec, after, after + 40, m_next);
  }

  // Suspend 0.2 s: -ESTRPIPE, resumed, counted once.
  const size_t before_suspend = rec.size();
  producer->device().suspend(0.2);
  ASSERT_TRUE(rec.waitFor(rec.size() + 60, 5.0));
  after = firstAfterDiscontinuity(rec, before_suspend, x0 + 1);
  ASSERT_LT(after + 40, rec.size()) << "no discontinuity reported after the suspend";
  EXPECT_EQ(rec.at(after)->xrun_count, x0 + 2);
  expectContiguousAndExact(rec, after, after + 40, locate(rec, after, producer->device()));

  // Unplug for 0.5 s: the nodelet loses the device, reopens it (back-off), counts the gap.
  const size_t before_unplug = rec.size();
  producer.reset();
  ros::WallDuration(0.5).sleep();
  producer = std::make_unique<Producer>();
  ASSERT_TRUE(rec.waitFor(rec.size() + 60, 10.0)) << "capture did not come back after the card was replugged";
  after = firstAfterDiscontinuity(rec, before_unplug, x0 + 2);
  ASSERT_LT(after + 40, rec.size());
  EXPECT_EQ(rec.at(after)->xrun_count, x0 + 3);
  const double outage_s = (rec.at(after)->first_sample_index - rec.at(after - 1)->first_sample_index) / double(kRate);
  EXPECT_GT(outage_s, 0.5);
  EXPECT_LT(outage_s, 3.0);
  // The replugged card's first chunk may start before the producer's first write (silence).
  expectContiguousAndExact(rec, after + 1, after + 40, locate(rec, after + 1, producer->device()));
}

// Misconfigured nodelets in the same manager report a clear error on /diagnostics, while a
// good one goes on publishing (the manager did not crash).
TEST(AudioCaptureErrors, ClearErrorsInDiagnosticsAndNoCrash) {
  Producer producer;
  ros::NodeHandle nh;
  std::mutex mutex;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> latest;
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArrayConstPtr& a) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& s : a->status) latest[s.name] = s;
      });
  Recorder rec(nh);
  const std::map<std::string, std::vector<std::string>> expected = {
      {"capture_bad_rate", {"cannot capture a rate of 48000 Hz", "supports rates 44100-44100 Hz", "formats S16_LE"}},
      {"capture_bad_format", {"cannot capture format S32_LE", "formats S16_LE"}},
      {"capture_bad_channels", {"cannot capture 4 channels", "2-2 channels"}},
      {"capture_missing", {"cannot open ALSA capture device", "No such device"}},
      {"capture_bad_param", {"invalid parameters", "format 'S24'"}},
  };
  std::map<std::string, std::string> found;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::WallTime::now() < end && found.size() < expected.size()) {
    ros::WallDuration(0.1).sleep();
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& e : expected) {
      for (const auto& s : latest) {
        // diagnostic_updater names a status "<node name without the leading slash>: <task>".
        if (s.first.rfind(e.first + ":", 0) != 0 || s.second.level != diagnostic_msgs::DiagnosticStatus::ERROR)
          continue;
        bool all = true;
        for (const auto& part : e.second) all = all && s.second.message.find(part) != std::string::npos;
        if (all) found[e.first] = s.second.message;
      }
    }
  }
  for (const auto& e : expected) {
    EXPECT_TRUE(found.count(e.first)) << e.first << " did not report the expected error";
    if (found.count(e.first)) printf("%s: %s\n", e.first.c_str(), found[e.first].c_str());
  }
  const size_t n = rec.size();
  EXPECT_TRUE(rec.waitFor(n + 50, 5.0)) << "the good nodelet in the same manager stopped publishing";
}

namespace {

// Interaural level difference (dB, > 0: left louder) and the lag (samples, > 0: the right ear
// lags) maximising the interaural cross-correlation, over messages [begin, end).
void interaural(Recorder& rec, size_t begin, size_t end, double* ild_db, int* lag) {
  std::vector<float> l, r;
  for (size_t i = begin; i < end; ++i) {
    const auto msg = rec.at(i);
    for (size_t s = 0; s + 1 < msg->samples.size(); s += 2) {
      l.push_back(msg->samples[s]);
      r.push_back(msg->samples[s + 1]);
    }
  }
  double el = 0.0, er = 0.0;
  for (size_t n = 0; n < l.size(); ++n) {
    el += double(l[n]) * l[n];
    er += double(r[n]) * r[n];
  }
  *ild_db = 10.0 * std::log10(el / er);
  double best = -1e300;
  for (int k = -44; k <= 44; ++k) {  // +-1 ms
    double c = 0.0;
    for (size_t n = 44; n + 44 < l.size(); ++n) c += double(l[n]) * r[n + k];
    if (c > best) {
      best = c;
      *lag = k;
    }
  }
}

}  // namespace

// The simulation's chain (FakeAudioNodelet -> fake card -> AudioCaptureNodelet): a source 60 deg
// to the left, then (ground truth moved) 60 deg to the right, is heard on that side.
TEST(FakeAudioChain, TheSourceIsHeardWhereTheGroundTruthPutsIt) {
  ros::NodeHandle nh;
  Recorder rec(nh);
  ASSERT_TRUE(rec.waitFor(80, 20.0)) << "no audio from the simulated chain";
  double ild = 0.0;
  int lag = 0;
  interaural(rec, 30, 80, &ild, &lag);  // 0.5 s with the static source (no ground truth yet)
  printf("source 60 deg left: ILD %.1f dB, right ear lags by %d samples\n", ild, lag);
  EXPECT_GT(ild, 3.0);
  EXPECT_GE(lag, 10);  // KEMAR's ITD at 60 deg is about 0.5 ms = 22 samples
  EXPECT_LE(lag, 35);

  ros::Publisher truth = nh.advertise<geometry_msgs::PointStamped>("/sim/source_in_head", 10);
  const size_t from = rec.size();
  ros::WallTime end = ros::WallTime::now() + ros::WallDuration(1.5);
  while (ros::WallTime::now() < end) {
    geometry_msgs::PointStamped p;
    p.header.stamp = ros::Time::now();
    p.header.frame_id = "head_truth";
    p.point.x = 0.5;
    p.point.y = -0.866;
    truth.publish(p);
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_GT(rec.size(), from + 100);
  interaural(rec, rec.size() - 50, rec.size(), &ild, &lag);
  printf("source 60 deg right: ILD %.1f dB, right ear lags by %d samples\n", ild, lag);
  EXPECT_LT(ild, -3.0);
  EXPECT_LE(lag, -10);
  EXPECT_GE(lag, -35);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "audio_capture_rostest");
  ros::NodeHandle pnh("~");
  pnh.param<std::string>("shm", g_shm, "/binloc_fake_audio");
  pnh.param<std::string>("topic", g_topic, "/binloc/audio");
  std::string format;
  pnh.param<std::string>("format", format, "S16_LE");
  if (!parseFormat(format, &g_format)) {
    fprintf(stderr, "audio_capture_rostest: bad ~format %s\n", format.c_str());
    return 2;
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
