// ALSA external I/O plugin `binloc_fake`: a user-space capture sound card whose samples come from
// a FakeAudioDevice through shared memory (fake_audio_ring.h). Loaded by alsa-lib into any
// capture application (arecord, the AudioCaptureNodelet) through the ALSA configuration in
// alsa/binloc_fake.conf.in; so the application runs its real snd_pcm_* code against it.
//
// Timing: the hardware pointer follows the card's clock (CLOCK_MONOTONIC from the segment's
// epoch), so the stream is paced in real time whatever the reader does. The poll descriptor is
// a timerfd armed for the instant at which the application's avail_min frames will have been
// captured, so a blocked reader wakes when its data is there, not a period later.
// Overrun: when the application lets `stop_threshold` (normally the buffer size) frames pile up,
// the pointer reports -EPIPE, as the kernel does for a real card.
//
// Config fields: `shm` (segment name, default "/binloc_fake_audio").
#include <alsa/asoundlib.h>
#include <alsa/pcm_external.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include "binloc/rt/clock.h"
#include "binloc_drivers/audio/alsa_format.h"
#include "binloc_drivers/audio/fake_audio_ring.h"

namespace {

using binloc::rt::monotonicNowNs;
using binloc_drivers::audio::alsaFormat;
using binloc_drivers::audio::FakeAudioHeader;
using binloc_drivers::audio::FakeAudioRingReader;
using binloc_drivers::audio::framesAt;
using binloc_drivers::audio::SampleFormat;

struct FakePcm {
  snd_pcm_ioplug_t io{};
  FakeAudioRingReader ring;
  int timer_fd = -1;
  uint64_t ring_base = 0;                // device frame of the stream's frame 0
  uint64_t hw_frames = 0;                // frames captured since start
  std::atomic<uint64_t> appl_frames{0};  // frames handed to the application since start
  snd_pcm_uframes_t avail_min = 1;
  snd_pcm_uframes_t stop_threshold = 0;  // 0 = the buffer size
  int64_t reported_suspend_end_ns = 0;   // the suspension already reported
};

FakePcm* self(snd_pcm_ioplug_t* io) { return static_cast<FakePcm*>(io->private_data); }

// The card's clock: it stands still during an injected stall.
int64_t cardTimeNs(const FakeAudioHeader& h, int64_t now) {
  const int64_t end = h.stall_end_ns.load(std::memory_order_acquire);
  const int64_t begin = h.stall_begin_ns.load(std::memory_order_relaxed);
  return (now >= begin && now < end) ? begin : now;
}

uint64_t capturedSinceStart(const FakePcm& p, int64_t now) {
  const FakeAudioHeader& h = p.ring.header();
  const uint64_t device = framesAt(h.epoch_ns, h.rate, cardTimeNs(h, now));
  return std::max(p.hw_frames, device > p.ring_base ? device - p.ring_base : 0);
}

snd_pcm_uframes_t stopThreshold(const FakePcm& p) {
  return p.stop_threshold == 0 ? p.io.buffer_size : std::min(p.stop_threshold, p.io.buffer_size);
}

// Arms the timerfd (one shot) for the moment the stream holds `frames` captured frames.
void armTimerFor(FakePcm& p, uint64_t frames) {
  const FakeAudioHeader& h = p.ring.header();
  const unsigned __int128 device = p.ring_base + frames;
  int64_t t = h.epoch_ns + static_cast<int64_t>((device * 1000000000u + h.rate - 1) / h.rate);
  const int64_t now = monotonicNowNs();
  // During a stall the clock stands still: look again a period later.
  if (t <= now) t = now + static_cast<int64_t>(p.io.period_size * 1000000000ull / h.rate);
  itimerspec spec{};
  spec.it_value = binloc::rt::toTimespec(t);
  timerfd_settime(p.timer_fd, TFD_TIMER_ABSTIME, &spec, nullptr);
}

int fakeStart(snd_pcm_ioplug_t* io) {
  FakePcm& p = *self(io);
  const FakeAudioHeader& h = p.ring.header();
  p.ring_base = framesAt(h.epoch_ns, h.rate, cardTimeNs(h, monotonicNowNs()));
  p.hw_frames = 0;
  p.appl_frames.store(0);
  armTimerFor(p, p.avail_min);
  return 0;
}

int fakeStop(snd_pcm_ioplug_t* io) {
  itimerspec off{};
  timerfd_settime(self(io)->timer_fd, 0, &off, nullptr);
  return 0;
}

snd_pcm_sframes_t fakePointer(snd_pcm_ioplug_t* io) {
  FakePcm& p = *self(io);
  if (io->state != SND_PCM_STATE_RUNNING) return static_cast<snd_pcm_sframes_t>(p.hw_frames % io->buffer_size);
  FakeAudioHeader& h = p.ring.header();
  const int64_t now = monotonicNowNs();
  if (h.alive.load(std::memory_order_acquire) == 0) {
    SNDERR("binloc_fake: the fake audio producer has gone (device unplugged)");
    snd_pcm_ioplug_set_state(io, SND_PCM_STATE_DISCONNECTED);
    return static_cast<snd_pcm_sframes_t>(p.hw_frames % io->buffer_size);
  }
  const int64_t suspend_end = h.suspend_end_ns.load(std::memory_order_acquire);
  if (now >= h.suspend_begin_ns.load(std::memory_order_relaxed) && now < suspend_end &&
      suspend_end != p.reported_suspend_end_ns) {
    p.reported_suspend_end_ns = suspend_end;
    snd_pcm_ioplug_set_state(io, SND_PCM_STATE_SUSPENDED);
    return static_cast<snd_pcm_sframes_t>(p.hw_frames % io->buffer_size);
  }
  p.hw_frames = capturedSinceStart(p, now);
  if (p.hw_frames - p.appl_frames.load(std::memory_order_relaxed) >= stopThreshold(p)) return -EPIPE;
  return static_cast<snd_pcm_sframes_t>(p.hw_frames % io->buffer_size);
}

snd_pcm_sframes_t fakeTransfer(snd_pcm_ioplug_t* io, const snd_pcm_channel_area_t* areas, snd_pcm_uframes_t offset,
                               snd_pcm_uframes_t size) {
  FakePcm& p = *self(io);
  // RW interleaved: one area whose step is the frame; channel 0 starts the frame.
  auto* dst = static_cast<unsigned char*>(areas[0].addr) + (areas[0].first + areas[0].step * offset) / 8;
  const uint64_t appl = p.appl_frames.load(std::memory_order_relaxed);
  p.ring.copyFrames(p.ring_base + appl, size, dst);
  p.appl_frames.store(appl + size, std::memory_order_relaxed);
  return static_cast<snd_pcm_sframes_t>(size);
}

int fakePollRevents(snd_pcm_ioplug_t* io, struct pollfd* pfd, unsigned int nfds, unsigned short* revents) {
  FakePcm& p = *self(io);
  *revents = 0;
  if (nfds != 1 || pfd[0].fd != p.timer_fd) return -EINVAL;
  if (!(pfd[0].revents & POLLIN)) return 0;
  // Anything but a running stream, or enough data, wakes the reader; alsa-lib then reads the
  // state (xrun, suspend, unplug) through the pointer callback.
  const FakeAudioHeader& h = p.ring.header();
  const int64_t now = monotonicNowNs();
  const uint64_t appl = p.appl_frames.load(std::memory_order_relaxed);
  const uint64_t avail = capturedSinceStart(p, now) - appl;
  const int64_t suspend_end = h.suspend_end_ns.load(std::memory_order_acquire);
  const bool suspended = now >= h.suspend_begin_ns.load(std::memory_order_relaxed) && now < suspend_end &&
                         suspend_end != p.reported_suspend_end_ns;
  if (io->state != SND_PCM_STATE_RUNNING || avail >= p.avail_min || suspended ||
      h.alive.load(std::memory_order_relaxed) == 0) {
    *revents = POLLIN;  // the timerfd stays readable until the reader has caught up
    return 0;
  }
  uint64_t expirations = 0;
  if (read(p.timer_fd, &expirations, sizeof expirations) < 0 && errno != EAGAIN) return -errno;
  armTimerFor(p, appl + p.avail_min);
  return 0;
}

int fakeSwParams(snd_pcm_ioplug_t* io, snd_pcm_sw_params_t* params) {
  FakePcm& p = *self(io);
  snd_pcm_sw_params_get_avail_min(params, &p.avail_min);
  p.avail_min = std::max<snd_pcm_uframes_t>(p.avail_min, 1);
  snd_pcm_sw_params_get_stop_threshold(params, &p.stop_threshold);
  return 0;
}

int fakePrepare(snd_pcm_ioplug_t* io) {
  FakePcm& p = *self(io);
  p.hw_frames = 0;
  p.appl_frames.store(0);
  return p.ring.header().alive.load() != 0 ? 0 : -ENODEV;
}

// After a suspension the stream goes on where it stopped (a card captures nothing while powered
// down): the clock is re-anchored so that the hardware pointer continues from its old value.
int fakeResume(snd_pcm_ioplug_t* io) {
  FakePcm& p = *self(io);
  const FakeAudioHeader& h = p.ring.header();
  // alsa-lib's ioplug drops resume's return value (snd_pcm_resume returns 0 whatever we say),
  // so an application would spin on -ESTRPIPE while the card is down: wait here instead, for at
  // most 100 ms per call, so that no caller is held long.
  const int64_t remaining = h.suspend_end_ns.load(std::memory_order_acquire) - monotonicNowNs();
  if (remaining > 0) {
    const int64_t wait = std::min<int64_t>(remaining, 100000000);
    binloc::rt::sleepForNs(wait);
    if (wait < remaining) return -EAGAIN;  // still down: the stream stays SUSPENDED
  }
  p.ring_base = framesAt(h.epoch_ns, h.rate, cardTimeNs(h, monotonicNowNs())) - p.hw_frames;
  armTimerFor(p, p.appl_frames.load() + p.avail_min);
  snd_pcm_ioplug_set_state(io, SND_PCM_STATE_RUNNING);
  return 0;
}

int fakeClose(snd_pcm_ioplug_t* io) {
  FakePcm* p = self(io);
  if (p->timer_fd >= 0) close(p->timer_fd);
  delete p;
  return 0;
}

void fakeDump(snd_pcm_ioplug_t* io, snd_output_t* out) {
  const FakeAudioHeader& h = self(io)->ring.header();
  snd_output_printf(out, "binloc fake sound card: %u Hz, %u channels, ring %u frames, underruns %llu\n", h.rate,
                    h.channels, h.capacity_frames, static_cast<unsigned long long>(h.underrun_frames.load()));
}

const snd_pcm_ioplug_callback_t kCallbacks = [] {
  snd_pcm_ioplug_callback_t cb{};
  cb.start = fakeStart;
  cb.stop = fakeStop;
  cb.pointer = fakePointer;
  cb.transfer = fakeTransfer;
  cb.close = fakeClose;
  cb.sw_params = fakeSwParams;
  cb.prepare = fakePrepare;
  cb.resume = fakeResume;
  cb.poll_revents = fakePollRevents;
  cb.dump = fakeDump;
  return cb;
}();

int openFakePcm(snd_pcm_t** pcmp, const char* name, snd_config_t* conf, snd_pcm_stream_t stream, int mode) {
  std::string shm = "/binloc_fake_audio";
  snd_config_iterator_t i, next;
  snd_config_for_each(i, next, conf) {
    snd_config_t* n = snd_config_iterator_entry(i);
    const char* id = nullptr;
    if (snd_config_get_id(n, &id) < 0) continue;
    if (strcmp(id, "comment") == 0 || strcmp(id, "type") == 0 || strcmp(id, "hint") == 0) continue;
    if (strcmp(id, "shm") == 0) {
      const char* value = nullptr;
      if (snd_config_get_string(n, &value) < 0) {
        SNDERR("binloc_fake: field shm must be a string");
        return -EINVAL;
      }
      shm = value;
      continue;
    }
    SNDERR("binloc_fake: unknown field %s (known: shm)", id);
    return -EINVAL;
  }
  if (stream != SND_PCM_STREAM_CAPTURE) {
    SNDERR("binloc_fake: the fake sound card has capture streams only");
    return -EINVAL;
  }
  auto* p = new FakePcm;
  std::string why;
  int err = p->ring.open(shm, &why);
  if (err < 0) {
    SNDERR("binloc_fake: %s", why.c_str());
    delete p;
    return err;
  }
  p->timer_fd = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
  if (p->timer_fd < 0) {
    err = -errno;
    SNDERR("binloc_fake: timerfd_create: %s", strerror(errno));
    delete p;
    return err;
  }
  p->io.version = SND_PCM_IOPLUG_VERSION;
  p->io.name = "binloc fake sound card";
  p->io.flags = SND_PCM_IOPLUG_FLAG_MONOTONIC;
  p->io.poll_fd = p->timer_fd;
  p->io.poll_events = POLLIN;
  p->io.mmap_rw = 0;
  p->io.callback = &kCallbacks;
  p->io.private_data = p;
  err = snd_pcm_ioplug_create(&p->io, name, stream, mode);
  if (err < 0) {
    close(p->timer_fd);
    delete p;
    return err;
  }
  // The card offers exactly what the producer configured: one format, rate and channel count.
  const FakeAudioHeader& h = p->ring.header();
  const unsigned int access[] = {SND_PCM_ACCESS_RW_INTERLEAVED};
  const unsigned int format[] = {static_cast<unsigned int>(alsaFormat(p->ring.format()))};
  const unsigned int frame_bytes = static_cast<unsigned int>(p->ring.frameBytes());
  if ((err = snd_pcm_ioplug_set_param_list(&p->io, SND_PCM_IOPLUG_HW_ACCESS, 1, access)) < 0 ||
      (err = snd_pcm_ioplug_set_param_list(&p->io, SND_PCM_IOPLUG_HW_FORMAT, 1, format)) < 0 ||
      (err = snd_pcm_ioplug_set_param_minmax(&p->io, SND_PCM_IOPLUG_HW_CHANNELS, h.channels, h.channels)) < 0 ||
      (err = snd_pcm_ioplug_set_param_minmax(&p->io, SND_PCM_IOPLUG_HW_RATE, h.rate, h.rate)) < 0 ||
      (err = snd_pcm_ioplug_set_param_minmax(&p->io, SND_PCM_IOPLUG_HW_PERIOD_BYTES, 16 * frame_bytes,
                                             h.capacity_frames / 8 * frame_bytes)) < 0 ||
      // At most a quarter of the ring: the producer writes up to half a ring ahead of the clock.
      (err = snd_pcm_ioplug_set_param_minmax(&p->io, SND_PCM_IOPLUG_HW_BUFFER_BYTES, 32 * frame_bytes,
                                             h.capacity_frames / 4 * frame_bytes)) < 0 ||
      (err = snd_pcm_ioplug_set_param_minmax(&p->io, SND_PCM_IOPLUG_HW_PERIODS, 2, 1024)) < 0) {
    snd_pcm_ioplug_delete(&p->io);  // calls fakeClose
    return err;
  }
  *pcmp = p->io.pcm;
  return 0;
}

}  // namespace

// The entry point alsa-lib looks up by name (`_snd_pcm_binloc_fake_open`), with its version tag.
#pragma GCC visibility push(default)
extern "C" {
SND_PCM_PLUGIN_DEFINE_FUNC(binloc_fake) {
  (void)root;
  return openFakePcm(pcmp, name, conf, stream, mode);
}
SND_PCM_PLUGIN_SYMBOL(binloc_fake);
}
#pragma GCC visibility pop
