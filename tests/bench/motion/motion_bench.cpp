// Opening (map + full validation) the default motion.blob, and decoding one frame + FK.
// Never asserts timings.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "motion/motion_database.hpp"

namespace {

const std::string& blob_path() {
  static const std::string p = std::string(KIOSK_BUILD_DIR) + "/data/motion.blob";
  return p;
}

void BM_MapAndValidate(benchmark::State& state) {
  if (!std::filesystem::exists(blob_path())) return state.SkipWithError("no build/data/motion.blob");
  for (auto _ : state) {
    auto db = kiosk::motion::MotionDatabase::open_file(blob_path());
    if (!db) return state.SkipWithError(db.error().message.c_str());
    benchmark::DoNotOptimize(db->frame_count());
  }
}
BENCHMARK(BM_MapAndValidate)->Unit(benchmark::kMicrosecond);

void BM_DecodeFrameAndFk(benchmark::State& state) {
  if (!std::filesystem::exists(blob_path())) return state.SkipWithError("no build/data/motion.blob");
  auto db = kiosk::motion::MotionDatabase::open_file(blob_path());
  if (!db) return state.SkipWithError(db.error().message.c_str());
  const auto joints = static_cast<std::size_t>(db->joint_count());
  std::vector<Eigen::Quaternionf> local(joints), rot(joints);
  std::vector<Eigen::Vector3f> pos(joints);
  std::uint32_t frame = 0;
  for (auto _ : state) {
    db->decode_model_pose(frame, local, pos, rot);
    benchmark::DoNotOptimize(pos.data());
    frame = (frame + 7919) % db->frame_count();
  }
  state.counters["joints"] = static_cast<double>(joints);
}
BENCHMARK(BM_DecodeFrameAndFk)->Unit(benchmark::kNanosecond);

}  // namespace
