#include "firmware/service/version_text.hpp"

#include <cstring>
#include <fstream>

#include "blob/format.hpp"
#include "firmware/appliance_update.hpp"
#include "firmware/service/content_versions.hpp"
#include "motion/motion_format.hpp"
#include "update/bundle_format.hpp"

namespace kiosk::firmware {
namespace {

// A blob's header only (the runtime checks the rest when it runs the content): its version and
// build id, or why it cannot be read.
std::string blob_line(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  blob::BlobHeader h{};
  if (!in || !in.read(reinterpret_cast<char*>(&h), sizeof h)) return file.string() + ": cannot be read";
  if (std::memcmp(h.magic, blob::kMagic, sizeof h.magic) != 0) return file.string() + ": not a blob";
  const BlobIdentity id = blob_identity(h);
  return file.filename().string() + " v" + std::to_string(id.content_version) + " build " + id.build_id;
}

}  // namespace

std::string version_text(const std::filesystem::path& content_dir) {
  std::string s = std::string("guide-appliance ") + firmware_version() + "\n";
  s += "formats: blob container " + std::to_string(blob::kFormatMajor) + "." + std::to_string(blob::kFormatMinor) +
       ", motion " + std::to_string(motion::kMotionFormatVersion) + ", bundle " +
       std::to_string(update::kBundleFormatVersion) + "\n";
  s += "content " + content_dir.string() + ": " + blob_line(content_dir / "motion.blob") + ", " +
       blob_line(content_dir / "map.blob") + "\n";
  return s;
}

}  // namespace kiosk::firmware
