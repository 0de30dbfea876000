#pragma once
// Lock-free "latest value" hand-off (a triple buffer) from one writer thread to one reader
// thread: the writer fills a back buffer and publishes it; the reader takes the newest
// published value. Neither side ever waits or allocates; intermediate values may be skipped,
// which is what an out port wants (the reader shows the newest data). The three buffers are
// constructed up front, so a T with fixed-capacity storage is copied without allocation.
#include <atomic>
#include <cstdint>

namespace binloc {
namespace rt {

template <class T>
class LatestValue {
 public:
  LatestValue() = default;
  LatestValue(const LatestValue&) = delete;
  LatestValue& operator=(const LatestValue&) = delete;

  /// Writer: the buffer to fill (it holds whatever was written there two publishes ago).
  T& back() { return buffers_[back_]; }
  /// Writer: publishes back() as the newest value.
  void publish() {
    last_ = back_;
    const std::uint8_t previous =
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = previous & kIndex;
  }
  /// Writer: the value it published last (the reader may be reading it too; both only read it
  /// until the writer's next publish()).
  const T& lastPublished() const { return buffers_[last_]; }

  /// Reader: takes the newest published value if there is one not yet taken; returns whether
  /// front() changed.
  bool fetch() {
    if (!(middle_.load(std::memory_order_relaxed) & kFresh)) return false;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndex;
    return true;
  }
  /// Reader: the value taken by the last successful fetch().
  const T& front() const { return buffers_[front_]; }

 private:
  static constexpr std::uint8_t kIndex = 0x3, kFresh = 0x4;
  T buffers_[3];
  std::uint8_t back_ = 0;                // writer-owned
  std::uint8_t last_ = 2;                // writer-owned: the buffer published last
  std::uint8_t front_ = 1;               // reader-owned
  std::atomic<std::uint8_t> middle_{2};  // shared: index | fresh flag
};

}  // namespace rt
}  // namespace binloc
