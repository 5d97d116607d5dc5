// Which content runs, and the health bookkeeping around a switch (what Mender calls commit and
// RAUC mark-good, for content instead of a rootfs):
//   start_content_run()  at boot, and when a hot swap starts running newly installed content:
//                        counts runs on trial content; after max_trial_runs runs that never
//                        reached a health check (three crashes in a row) it falls back to the
//                        previous slot and records why. The slot is re-hashed against its
//                        manifest first; a damaged slot falls back too.
//   mark_good()          the health check passed (blobs valid, every route plans, frames render).
//   roll_back(reason)    the health check failed: back to the previous slot, reason recorded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/result.hpp"
#include "firmware/update/update_config.hpp"

namespace kiosk::update {

struct ContentChoice {
  Slot slot = Slot::factory;
  std::filesystem::path dir;  // what --content would be
  std::uint64_t version = 0;
  bool trial = false;  // health not confirmed yet: call mark_good() or roll_back()
  std::string note;    // e.g. "fell back to slot a: 3 runs of v7 without a health check"
};

Result<ContentChoice> start_content_run(const UpdateConfig& config);
Status mark_good(const UpdateConfig& config);
Result<ContentChoice> roll_back(const UpdateConfig& config, const std::string& reason);

}  // namespace kiosk::update
