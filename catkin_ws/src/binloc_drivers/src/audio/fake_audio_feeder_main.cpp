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
#include <map>
#include <string>
#include <vector>

#include "binloc/rt/clock.h"
#include "binloc_drivers/audio/fake_audio_device.h"
#include "binloc_drivers/audio/test_pattern.h"

namespace {

using namespace binloc_drivers::audio;

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

const char* kUsage =
    "usage: binloc_fake_audio_feeder [--shm /name] [--format S16_LE|S32_LE|FLOAT_LE] [--rate HZ]\n"
    "         [--channels N] [--signal pattern|silence] [--lead-ms MS] [--duration S]\n"
    "         [--stall-at S --stall-for S] [--gap-at S --gap-for S] [--suspend-at S --suspend-for S]\n"
    "       binloc_fake_audio_feeder --check-raw FILE [--format F] [--channels N]\n";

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
  std::map<std::string, std::string> opt = {
      {"--shm", "/binloc_fake_audio"}, {"--format", "S16_LE"}, {"--rate", "44100"}, {"--channels", "2"},
      {"--signal", "pattern"},         {"--lead-ms", "20"},    {"--duration", "0"}};
  const std::vector<std::string> known = {"--shm",     "--format",     "--rate",        "--channels",  "--signal",
                                          "--lead-ms", "--duration",   "--stall-at",    "--stall-for", "--gap-at",
                                          "--gap-for", "--suspend-at", "--suspend-for", "--check-raw"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("__", 0) == 0) continue;  // roslaunch's __name:=, __log:=
    if (a == "--help" || a == "-h") {
      fputs(kUsage, stdout);
      return 0;
    }
    bool ok = false;
    for (const std::string& k : known) ok = ok || a == k;
    if (!ok || i + 1 >= argc) {
      fprintf(stderr, "binloc_fake_audio_feeder: unknown option or missing value: %s\n%s", a.c_str(), kUsage);
      return 2;
    }
    opt[a] = argv[++i];
  }
  SampleFormat format{};
  if (!parseFormat(opt["--format"], &format)) {
    fprintf(stderr, "binloc_fake_audio_feeder: format %s is not one of %s\n", opt["--format"].c_str(),
            supportedFormatNames().c_str());
    return 2;
  }
  const auto channels = static_cast<uint32_t>(std::atoi(opt["--channels"].c_str()));
  if (opt.count("--check-raw")) return checkRaw(opt["--check-raw"], format, channels);

  const bool silence = opt["--signal"] == "silence";
  if (!silence && opt["--signal"] != "pattern") {
    fprintf(stderr, "binloc_fake_audio_feeder: --signal must be pattern or silence\n");
    return 2;
  }
  auto event = [&](const char* at, const char* duration) {
    Event e;
    if (opt.count(at)) e.at = std::atof(opt[at].c_str());
    if (opt.count(duration)) e.duration = std::atof(opt[duration].c_str());
    return e;
  };
  Event stall = event("--stall-at", "--stall-for"), gap = event("--gap-at", "--gap-for"),
        suspend = event("--suspend-at", "--suspend-for");
  const double duration = std::atof(opt["--duration"].c_str());
  const double lead_s = std::atof(opt["--lead-ms"].c_str()) / 1000.0;

  FakeAudioConfig config;
  config.shm_name = opt["--shm"];
  config.format = format;
  config.rate = static_cast<uint32_t>(std::atoi(opt["--rate"].c_str()));
  config.channels = channels;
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
