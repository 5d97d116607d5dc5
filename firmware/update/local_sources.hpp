// Bundles that arrive as files: the inbox folder on the data partition, and a USB stick (a
// bundle at the root of any filesystem mounted after the watcher started, found through
// /proc/self/mountinfo). Both only find files; the agent installs them.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk::update {

inline constexpr const char* kBundleSuffix = ".bundle";

// *.bundle directly in `dir`, by name (a writer copies as NAME.part and renames when done).
std::vector<std::filesystem::path> bundles_in(const std::filesystem::path& dir);

// Mount points listed in a mountinfo text (field 5, octal escapes such as \040 decoded).
Result<std::vector<std::string>> parse_mountinfo(const std::string& text, const std::string& name);

class UsbWatcher {
 public:
  explicit UsbWatcher(std::filesystem::path mountinfo = "/proc/self/mountinfo") : mountinfo_(std::move(mountinfo)) {}

  // Remembers what is mounted now: those are not sticks that just arrived.
  Status start();
  // Bundles at the root of filesystems mounted since the last call (or since start()); a mount
  // point that goes away and comes back counts as new again.
  Result<std::vector<std::filesystem::path>> poll();

 private:
  Result<std::set<std::string>> mounted() const;
  std::filesystem::path mountinfo_;
  std::set<std::string> known_;
};

}  // namespace kiosk::update
