// What a slot holds, written into it last before the switch (<slot>/slot.manifest): the content
// version and each file's size and BLAKE2b-256 hash. verify_slot() re-hashes the files against
// it, so a slot is known complete (never a mix of two contents) before it is run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "update/bundle_format.hpp"

namespace kiosk::update {

struct SlotFile {
  std::string name;  // motion.blob, map.blob, poster.png
  std::uint64_t size = 0;
  Hash hash{};
};

struct SlotManifest {
  std::uint64_t content_version = 0;
  std::vector<SlotFile> files;
};

inline constexpr const char* kSlotManifestName = "slot.manifest";

std::string format_slot_manifest(const SlotManifest& m);
Result<SlotManifest> read_slot_manifest(const std::filesystem::path& slot_dir);
// Every file of the manifest present with its size and hash.
Result<SlotManifest> verify_slot(const std::filesystem::path& slot_dir);

}  // namespace kiosk::update
