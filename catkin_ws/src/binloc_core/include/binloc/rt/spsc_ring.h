#pragma once
// Bounded single-producer single-consumer ring of fixed-size slots, lock-free and wait-free.
// All slots are allocated by the constructor; push and pop never allocate, never block, and
// only copy into or out of a slot. One thread produces, one other thread consumes.
#include <atomic>
#include <cstddef>
#include <memory>

namespace binloc {
namespace rt {

template <class T>
class SpscRing {
 public:
  explicit SpscRing(std::size_t capacity) : capacity_(capacity + 1), slots_(new T[capacity + 1]) {}
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  std::size_t capacity() const { return capacity_ - 1; }

  /// Producer: the free slot to fill in place, or nullptr when the ring is full.
  T* beginPush() {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (next(head) == tail_.load(std::memory_order_acquire)) return nullptr;
    return &slots_[head];
  }
  /// Producer: makes the slot returned by beginPush() visible to the consumer.
  void commitPush() { head_.store(next(head_.load(std::memory_order_relaxed)), std::memory_order_release); }
  bool tryPush(const T& value) {
    T* slot = beginPush();
    if (!slot) return false;
    *slot = value;
    commitPush();
    return true;
  }

  /// Consumer: the oldest slot, or nullptr when the ring is empty. Valid until popFront().
  const T* front() const {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return nullptr;
    return &slots_[tail];
  }
  void popFront() { tail_.store(next(tail_.load(std::memory_order_relaxed)), std::memory_order_release); }
  bool tryPop(T* out) {
    const T* slot = front();
    if (!slot) return false;
    *out = *slot;
    popFront();
    return true;
  }

 private:
  std::size_t next(std::size_t i) const { return i + 1 == capacity_ ? 0 : i + 1; }

  const std::size_t capacity_;
  std::unique_ptr<T[]> slots_;
  // Producer and consumer indices on separate cache lines so the two threads do not false-share.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace rt
}  // namespace binloc
