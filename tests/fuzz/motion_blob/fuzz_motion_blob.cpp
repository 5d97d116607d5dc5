// Fuzz target for motion.blob: the container reader and MotionDatabase's validation on any
// bytes, then (when it opens) every accessor over every frame. Never a crash, an
// out-of-bounds read or an unbounded allocation. Seeds: tiny compiled blobs (see README.md).
#include <cstdint>
#include <cstring>
#include <vector>

#include "blob/reader.hpp"
#include "motion/motion_database.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint64_t> storage((size + 7) / 8);  // 8-byte aligned, as a mapping is
  if (size > 0) std::memcpy(storage.data(), data, size);
  std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(storage.data()), size);
  (void)kiosk::blob::inspect(bytes, "fuzz.blob");
  auto db = kiosk::motion::MotionDatabase::open(bytes, "fuzz.blob");
  if (!db) return 0;
  const auto joints = static_cast<std::size_t>(db->joint_count());
  std::vector<Eigen::Quaternionf> local(joints), rot(joints);
  std::vector<Eigen::Vector3f> pos(joints);
  volatile float sink = 0;
  for (std::uint32_t f = 0; f < db->frame_count(); ++f) {
    db->decode_model_pose(f, local, pos, rot);
    sink = sink + pos[joints - 1].x() + db->fingertip_board_m()[f].x;
    for (const auto& t : db->transitions(f)) sink = sink + static_cast<float>(t.to_frame);
    if (auto next = db->next_frame(f)) sink = sink + static_cast<float>(*next);
  }
  for (std::uint32_t s = 0; s < db->state_count(); ++s) sink = sink + static_cast<float>(db->state(s).name.size());
  for (std::uint32_t t = 0; t < db->take_count(); ++t) sink = sink + static_cast<float>(db->take(t).name.size());
  return 0;
}
