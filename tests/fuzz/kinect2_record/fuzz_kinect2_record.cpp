// Fuzz target for the record file: any bytes give a recording or an error naming the file and
// section, never a crash; a recording's packets then go through the frame assembler.
#include <cstdint>

#include "hal/kinect2/frame_assembler.hpp"
#include "hal/kinect2/record_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kiosk::hal::kinect2;
  auto rec = parse_recording({data, size}, "fuzz.k2r");
  if (!rec) {
    if (rec.error().message.rfind("fuzz.k2r: ", 0) != 0) __builtin_trap();
    return 0;
  }
  FrameAssembler assembler(rec->packet_capacity);
  RawFrame spare;
  for (std::size_t i = 0; i < rec->packet_count(); ++i) {
    const PacketView p = rec->packet(i);
    if (assembler.push_packet(p.data, p.status_ok)) assembler.exchange(spare);
  }
  return 0;
}
