// SpscQueue<T, N>: a bounded lock-free queue for exactly one producer thread and one consumer
// thread (e.g. the speech worker hands results to the tick thread). Storage is inline, so
// neither side allocates; push() and pop() never block: a full queue refuses the push, an empty
// one returns nothing. T must be trivially copyable (a plain event struct).
//
// Indices run freely (wrapping at 2^64) and a slot is index % N. The producer publishes a slot
// with a release store of head_; the consumer reads head_ with acquire before touching the slot
// and frees it with a release store of tail_, which the producer reads with acquire.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <type_traits>

namespace kiosk {

template <class T, std::size_t N>
class SpscQueue {
  static_assert(N > 0, "SpscQueue needs at least one slot");
  static_assert(std::is_trivially_copyable_v<T>, "SpscQueue holds plain values");

 public:
  // Producer side. False when the queue is full (the value is dropped).
  bool push(const T& value) {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == N) return false;
    slots_[head % N] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Nothing when the queue is empty.
  std::optional<T> pop() {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return std::nullopt;
    T value = slots_[tail % N];
    tail_.store(tail + 1, std::memory_order_release);
    return value;
  }

  // Either side; exact only when the other side is idle.
  std::size_t size() const {
    return std::size_t(head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire));
  }
  bool empty() const { return size() == 0; }
  static constexpr std::size_t capacity() { return N; }

 private:
  static constexpr std::size_t kLine = 64;             // keep the two indices on separate cache lines
  alignas(kLine) std::atomic<std::uint64_t> head_{0};  // next slot the producer writes
  alignas(kLine) std::atomic<std::uint64_t> tail_{0};  // next slot the consumer reads
  alignas(kLine) std::array<T, N> slots_{};
};

}  // namespace kiosk
