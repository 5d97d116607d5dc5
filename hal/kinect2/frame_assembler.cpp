#include "hal/kinect2/frame_assembler.hpp"

#include <algorithm>
#include <cstring>

#include "hal/kinect2/bytes.hpp"

namespace kiosk::hal::kinect2 {

FrameAssembler::FrameAssembler(std::size_t packet_capacity)
    : packet_capacity_(packet_capacity), scratch_(kSubImageBytes) {}

void FrameAssembler::reset() {
  accumulated_ = 0;
  spoilt_ = false;
  have_sequence_ = false;
  emitted_ = false;
  mask_ = 0;
  last_subsequence_ = -1;
}

bool FrameAssembler::push_packet(std::span<const std::uint8_t> data, bool status_ok) {
  ++counters_.packets;
  if (!status_ok) {
    ++counters_.packets_bad_status;
    if (accumulated_ > 0 || !spoilt_) ++counters_.sub_images_spoilt;
    accumulated_ = 0;
    spoilt_ = true;
    return false;
  }
  if (data.empty()) {
    ++counters_.packets_empty;
    if (accumulated_ > 0) ++counters_.sub_images_bad_size;
    accumulated_ = 0;
    spoilt_ = false;
    return false;
  }
  const bool short_packet = data.size() < packet_capacity_;
  if (spoilt_) {
    if (short_packet) spoilt_ = false;
    return false;
  }
  if (accumulated_ + data.size() > kSubImageWithFooterBytes) {
    ++counters_.sub_images_bad_size;
    accumulated_ = 0;
    spoilt_ = !short_packet;
    return false;
  }
  if (accumulated_ == 0) start_sub_image();
  append(data);
  if (accumulated_ == kSubImageWithFooterBytes) {
    accumulated_ = 0;
    return accept_footer();
  }
  if (short_packet) {
    ++counters_.sub_images_bad_size;
    accumulated_ = 0;
  }
  return false;
}

void FrameAssembler::start_sub_image() {
  // Write where the next subsequence belongs, unless that slot already holds this frame's data.
  const int expected = (last_subsequence_ + 1) % kSubImages;
  target_slot_ = (mask_ >> expected & 1) ? -1 : expected;
}

std::uint8_t* FrameAssembler::target_data() {
  return target_slot_ < 0 ? scratch_.data()
                          : frame_.bytes.data() + static_cast<std::size_t>(target_slot_) * kSubImageBytes;
}

void FrameAssembler::append(std::span<const std::uint8_t> data) {
  std::size_t from = 0;
  if (accumulated_ < kSubImageBytes) {
    const std::size_t n = std::min(data.size(), kSubImageBytes - accumulated_);
    std::memcpy(target_data() + accumulated_, data.data(), n);
    accumulated_ += n;
    from = n;
  }
  const std::size_t rest = data.size() - from;
  if (rest > 0) {
    std::memcpy(footer_.data() + (accumulated_ - kSubImageBytes), data.data() + from, rest);
    accumulated_ += rest;
  }
}

bool FrameAssembler::accept_footer() {
  const std::span<const std::uint8_t> f(footer_);
  if (load_u32(f, kFooterMagic0) != 0) {
    ++counters_.footers_bad_magic;
    return false;
  }
  if (load_u32(f, kFooterLength) != kSubImageBytes) {
    ++counters_.footers_bad_length;
    return false;
  }
  const std::uint32_t sub = load_u32(f, kFooterSubsequence);
  if (sub >= static_cast<std::uint32_t>(kSubImages)) {
    ++counters_.footers_bad_subsequence;
    return false;
  }
  const std::uint32_t sequence = load_u32(f, kFooterSequence);
  if (!have_sequence_ || sequence != sequence_) {
    if (have_sequence_ && mask_ != 0 && !emitted_) ++counters_.frames_incomplete;
    have_sequence_ = true;
    sequence_ = sequence;
    mask_ = 0;
    emitted_ = false;
  }
  if (emitted_ || (mask_ >> sub & 1)) {
    ++counters_.sub_images_duplicate;
    return false;
  }
  std::uint8_t* slot = frame_.bytes.data() + static_cast<std::size_t>(sub) * kSubImageBytes;
  if (target_data() != slot) std::memcpy(slot, target_data(), kSubImageBytes);
  mask_ = static_cast<std::uint16_t>(mask_ | 1u << sub);
  last_subsequence_ = static_cast<int>(sub);
  ++counters_.sub_images;
  if (sub == 0) frame_.device_timestamp = load_u32(f, kFooterTimestamp);
  if (mask_ != kAllSubImagesMask) return false;
  frame_.sequence = sequence_;
  emitted_ = true;
  ++counters_.frames_complete;
  return true;
}

void FrameAssembler::exchange(RawFrame& spare) {
  std::swap(frame_, spare);
  if (frame_.bytes.size() != kRawFrameBytes + RawFrame::kPaddingBytes)
    frame_.bytes.assign(kRawFrameBytes + RawFrame::kPaddingBytes, 0);
}

}  // namespace kiosk::hal::kinect2
