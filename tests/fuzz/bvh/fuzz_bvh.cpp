// Fuzzes parse_bvh: any input gives a clip or an error, never a crash, a hang or an unbounded
// allocation. What parses is written back and read again, and FK runs on its first frame.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "capture/bvh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  kiosk::capture::BvhReadOptions options;
  options.max_values = std::size_t(1) << 20;  // keep each run small
  kiosk::Result<kiosk::capture::BvhClip> r = kiosk::capture::parse_bvh(text, "fuzz.bvh", options);
  if (!r.ok()) {
    if (r.error().message.empty()) std::abort();
    return 0;
  }
  const kiosk::Clip& clip = r->clip;
  if (!clip.skeleton.validate().ok() || clip.frame_count() < 1) std::abort();
  const auto n = static_cast<std::size_t>(clip.skeleton.joint_count());
  if (clip.local_rotations.size() != n * static_cast<std::size_t>(clip.frame_count())) std::abort();
  std::vector<Eigen::Vector3f> positions(n);
  std::vector<Eigen::Quaternionf> rotations(n);
  kiosk::local_to_model(clip.skeleton, clip.pose(0), positions, rotations);
  // Write back and read again, for clips of sane magnitude (metres written as "%.6f" of floats
  // near FLT_MAX can overflow on the way back, which is not what this checks).
  bool sane = clip.frame_count() <= 64 && n <= 256;
  for (const auto& p : clip.root_positions) sane = sane && p.cwiseAbs().maxCoeff() < 1e6f;
  for (const auto& o : clip.skeleton.rest_offsets) sane = sane && o.cwiseAbs().maxCoeff() < 1e6f;
  if (sane) {
    const std::string written = kiosk::capture::format_bvh(clip);
    if (!kiosk::capture::parse_bvh(written, "fuzz-rewritten.bvh").ok()) std::abort();
  }
  return 0;
}
