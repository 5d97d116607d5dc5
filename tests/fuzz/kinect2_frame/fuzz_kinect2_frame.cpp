// Fuzz target for the Kinect v2 frame assembler and decoder. The input is a program of packet
// operations, so that the fuzzer can build whole frames (3 MB) from a few hundred bytes:
//   op 0: a full packet of the next byte repeated      op 1: a short packet ending in a footer
//         (12 input bytes: sequence, subsequence, length; the data part's length from 2 more)
//   op 2: an empty packet                               op 3: a packet with a bad iso status
//   op 4: a raw packet of the next n (< 256) bytes      op 5: toggle the decoder's filters
// Every completed frame is decoded; nothing may crash, read out of bounds or allocate per frame.
#include <cstdint>
#include <cstring>
#include <vector>

#include "hal/kinect2/bytes.hpp"
#include "hal/kinect2/depth_decoder.hpp"
#include "hal/kinect2/frame_assembler.hpp"
#include "hal/kinect2/raw_frame_encoder.hpp"

namespace {

using namespace kiosk::hal::kinect2;

struct Fixture {
  DeviceTables tables = make_synthetic_tables(9, "000000000009");
  DepthDecoder plain = *DepthDecoder::create(tables, {});
  DepthDecoder filtered = *DepthDecoder::create(tables, {true, true});
  std::vector<std::uint16_t> depth = std::vector<std::uint16_t>(kPixels);
  std::vector<std::uint8_t> packet = std::vector<std::uint8_t>(kIsoPacketBytes);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Fixture& f = fixture();
  FrameAssembler assembler;
  RawFrame spare;
  bool filters = false;
  std::size_t at = 0;
  auto next = [&](std::size_t i = 0) -> std::uint8_t { return at + i < size ? data[at + i] : 0; };
  while (at < size) {
    const std::uint8_t op = next() % 6;
    ++at;
    std::span<const std::uint8_t> p;
    bool ok = true;
    switch (op) {
      case 0:
        std::memset(f.packet.data(), next(), kIsoPacketBytes);
        ++at;
        p = f.packet;
        break;
      case 1: {
        const std::size_t data_bytes =
            (static_cast<std::size_t>(next()) << 8 | next(1)) % (kIsoPacketBytes - kFooterBytes + 1);
        at += 2;
        std::memset(f.packet.data(), 0x5A, data_bytes);
        std::span<std::uint8_t> footer(f.packet.data() + data_bytes, kFooterBytes);
        std::memset(footer.data(), 0, kFooterBytes);
        store_u32(footer, kFooterSequence,
                  static_cast<std::uint32_t>(next()) | static_cast<std::uint32_t>(next(1)) << 8);
        store_u32(footer, kFooterSubsequence, next(2) % 12);
        store_u32(footer, kFooterLength, next(3) < 250 ? static_cast<std::uint32_t>(kSubImageBytes) : next(3));
        store_u32(footer, kFooterMagic0, next(4) < 250 ? 0u : next(4));
        at += 5;
        p = {f.packet.data(), data_bytes + kFooterBytes};
        break;
      }
      case 2:
        break;
      case 3:
        ok = false;
        p = f.packet;
        break;
      case 4: {
        const std::size_t n = std::min<std::size_t>(next(), size - std::min(size, at + 1));
        ++at;
        p = {data + at, n};
        at += n;
        break;
      }
      case 5:
        filters = !filters;
        break;
    }
    if (op == 5) continue;
    if (assembler.push_packet(p, ok)) {
      assembler.exchange(spare);
      DecodeStats s = (filters ? f.filtered : f.plain).decode(spare, f.depth);
      if (s.valid_pixels > kPixels) __builtin_trap();
      for (std::uint16_t z : f.depth)
        if (z != 0 && (z < 500 || z > 4500)) __builtin_trap();
    }
  }
  return 0;
}
