// binloc_fake_audio_feeder: a FakeAudioDevice producer for tests and for a look by hand.
//   feed (default): writes the test pattern (test_pattern.h) or silence into the fake card in
//     real time, optionally injecting a stall (-> overrun), a gap (stop feeding), a suspend.
//   --check-raw FILE: checks that a raw capture (arecord -t raw) is the pattern, contiguous.
// Arguments of the form __name:=... (added by roslaunch) are ignored, so it runs as a ROS node.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "binloc/io/cli.h"
#include "binloc/rt/clock.h"
#include "binloc_drivers/audio/fake_audio_device.h"
#include "binloc_drivers/audio/test_pattern.h"

namespace {

using namespace binloc_drivers::audio;

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

struct Event {
  double at = -1.0, duration = 0.0;
  bool done = false;
};

int checkRaw(const std::string& path, SampleFormat format, uint32_t channels) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fprintf(stderr, "binloc_fake_audio_feeder: cannot read %s\n", path.c_str());
    return 2;
  }
  const std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t frame_bytes = channels * bytesPerSample(format);
  const size_t frames = raw.size() / frame_bytes;
  if (frames == 0) {
    fprintf(stderr, "binloc_fake_audio_feeder: %s holds no frame\n", path.c_str());
    return 1;
  }
  std::vector<unsigned> identity(channels);
  for (uint32_t c = 0; c < channels; ++c) identity[c] = c;
  std::vector<float> samples(frames * channels);
  convertToFloat(format, raw.data(), frames, channels, identity, samples.data());
  uint64_t m = 0;
  // Where the capture started: search the first 10 minutes of the card's clock.
  if (!findPatternFrame(format, channels, samples.data(), 1, 0, 600ull * 384000, &m)) {
    fprintf(stderr, "%s: first frame is not the test pattern\n", path.c_str());
    return 1;
  }
  for (size_t f = 0; f < frames; ++f) {
    for (uint32_t c = 0; c < channels; ++c) {
      if (samples[f * channels + c] != patternValue(format, m + f, c)) {
        fprintf(stderr, "%s: frame %zu channel %u differs from the pattern (capture not contiguous)\n", path.c_str(), f,
                c);
        return 1;
      }
    }
  }
  printf("%s: %zu frames, the contiguous test pattern from device frame %llu\n", path.c_str(), frames,
         static_cast<unsigned long long>(m));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = binloc::cli;
  FakeAudioConfig config;
  config.shm_name = "/binloc_fake_audio";
  config.rate = 44100;
  config.channels = 2;
  std::string format_name = "S16_LE", signal = "pattern", check_raw;
  double lead_ms = 20.0, duration = 0.0;
  Event stall, gap, suspend;
  CLI::App app{
      "Feeds the fake sound card (binloc_fake) in real time with the test pattern or silence, with faults "
      "on request; or checks a raw capture (arecord -t raw) against the pattern.",
      "binloc_fake_audio_feeder"};
  cli::setUp(&app, BINLOC_VERSION);
  app.add_option("--shm", config.shm_name, "the fake card's shared-memory ring");
  app.add_option("--format", format_name, "sample format: " + supportedFormatNames());
  app.add_option("--rate", config.rate, "Hz");
  app.add_option("--channels", config.channels, "channels per frame");
  app.add_option("--signal", signal, "what is fed")->check(CLI::IsMember({"pattern", "silence"}));
  app.add_option("--lead-ms", lead_ms, "ms written ahead of the card's clock");
  app.add_option("--duration", duration, "s to feed; 0: until SIGINT or SIGTERM");
  const std::string never = " (negative: never)";
  app.add_option("--stall-at", stall.at, "s: the producer stalls (the card overruns)" + never);
  app.add_option("--stall-for", stall.duration, "s the stall lasts");
  app.add_option("--gap-at", gap.at, "s: the producer stops feeding" + never);
  app.add_option("--gap-for", gap.duration, "s the gap lasts");
  app.add_option("--suspend-at", suspend.at, "s: the card suspends" + never);
  app.add_option("--suspend-for", suspend.duration, "s the suspension lasts");
  app.add_option("--check-raw", check_raw, "check this raw capture instead of feeding (with --format, --channels)");
  app.footer(
      "Arguments of the form __name:=... (roslaunch's) are ignored, so it runs as a ROS node.\n"
      "Exit status: 0 on success (--check-raw: the capture is the contiguous pattern); 1 when the card cannot "
      "be created or the capture is not the pattern; 2 on bad usage (named on stderr) or an unreadable "
      "--check-raw file.");
  std::vector<char*> args;  // without roslaunch's arguments
  for (int i = 0; i < argc; ++i)
    if (i == 0 || std::strncmp(argv[i], "__", 2) != 0) args.push_back(argv[i]);
  if (const int status = cli::parse(&app, static_cast<int>(args.size()), args.data()); status >= 0) return status;
  SampleFormat format{};
  if (!parseFormat(format_name, &format))
    return cli::usageError(app, "--format " + format_name + " is not one of " + supportedFormatNames());
  config.format = format;
  const uint32_t channels = config.channels;
  if (!check_raw.empty()) return checkRaw(check_raw, format, channels);

  const bool silence = signal == "silence";
  const double lead_s = lead_ms / 1000.0;

  try {
    FakeAudioDevice device(config);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    printf("fake audio device %s: %s, %u Hz, %u channels, ring %u frames, %s\n", config.shm_name.c_str(),
           formatName(format), config.rate, channels, device.capacityFrames(), silence ? "silence" : "test pattern");
    fflush(stdout);
    const auto lead = static_cast<size_t>(lead_s * config.rate);
    std::vector<unsigned char> buffer;
    while (!g_stop) {
      const double t = static_cast<double>(device.deviceFrame()) / config.rate;
      if (duration > 0 && t >= duration) break;
      if (stall.at >= 0 && !stall.done && t >= stall.at) {
        device.stall(stall.duration);
        stall.done = true;
        printf("stall of %.3f s at %.3f s\n", stall.duration, t);
        fflush(stdout);
      }
      if (suspend.at >= 0 && !suspend.done && t >= suspend.at) {
        device.suspend(suspend.duration);
        suspend.done = true;
      }
      const bool in_gap = gap.at >= 0 && t >= gap.at && t < gap.at + gap.duration;
      if (!in_gap) {
        const size_t n = device.framesDue(lead);
        buffer.resize(n * device.frameBytes());
        if (silence) {
          device.writeSilence(n);
        } else {
          writePattern(format, channels, device.writtenFrames(), n, buffer.data());
          device.write(buffer.data(), n);
        }
      }
      binloc::rt::sleepForNs(static_cast<int64_t>(lead_s * 250e6));  // four refills per lead: the ring never runs dry
    }
    printf("fake audio device %s: %llu frames delivered, %llu underrun, %llu missed by the producer\n",
           config.shm_name.c_str(), static_cast<unsigned long long>(device.deliveredFrames()),
           static_cast<unsigned long long>(device.underrunFrames()),
           static_cast<unsigned long long>(device.missedFrames()));
  } catch (const std::exception& e) {
    fprintf(stderr, "binloc_fake_audio_feeder: %s\n", e.what());
    return 1;
  }
  return 0;
}
