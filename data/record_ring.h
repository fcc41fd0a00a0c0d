#pragma once
// A bounded ring of records between producers and the one writer thread.
//
// Producers serialize among themselves (the caller holds a producer lock); the writer never
// takes that lock. Producer and writer meet only through two atomic counters: `head` (next
// slot to fill, advanced by the producer with release order after the slot is written) and
// `tail` (next slot to drain, advanced by the writer after it is done with a slot). So the
// writer can keep a slot while SQLite works on it and no producer ever waits for that.

#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace balance::data {

template <typename T>
class RecordRing {
 public:
  // Capacity is rounded up to a power of two (at least 2).
  explicit RecordRing(std::size_t capacity)
      : slots_(std::bit_ceil(capacity < 2 ? std::size_t{2} : capacity)),
        mask_(slots_.size() - 1) {}

  std::size_t capacity() const { return slots_.size(); }

  // Producer side (one producer at a time).
  std::size_t used() const {
    return static_cast<std::size_t>(head_.load(std::memory_order_relaxed) -
                                    tail_.load(std::memory_order_acquire));
  }
  std::size_t freeSlots() const { return capacity() - used(); }
  // The slot to fill next; only when freeSlots() > 0.
  T& next() { return slots_[head_.load(std::memory_order_relaxed) & mask_]; }
  void publish() { head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

  // Writer side.
  std::size_t available() const {
    return static_cast<std::size_t>(head_.load(std::memory_order_acquire) -
                                    tail_.load(std::memory_order_relaxed));
  }
  // The oldest record not yet released; only when available() > 0.
  T& front() { return slots_[tail_.load(std::memory_order_relaxed) & mask_]; }
  void release() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

 private:
  std::vector<T> slots_;
  std::size_t mask_;
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
};

}  // namespace balance::data
