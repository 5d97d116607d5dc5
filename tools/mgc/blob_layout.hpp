// Laying out motion.blob's sections (runtime/motion/motion_format.hpp) from the compiler's
// results, and the build report.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/result.hpp"
#include "mgc/compile.hpp"

namespace kiosk::mgc {

struct LayoutInputs {
  const MotionSet& set;
  const std::vector<Eigen::Vector3f>& positions;  // world joint positions, frame-major
  std::vector<float> facing_rad;
  const std::vector<StateResult>& states;
  const PackedFrames& packed;
  const CompileOptions& options;
};

Result<std::vector<std::byte>> lay_out_blob(const LayoutInputs& in);

// Bytes of the same poses as float32 root position + float32 quaternion per joint.
std::uint64_t raw_float_bytes(const MotionSet& set);

nlohmann::json build_report(const LayoutInputs& in, std::size_t blob_bytes);

}  // namespace kiosk::mgc
