#include "firmware/service/content_versions.hpp"

namespace kiosk::firmware {

std::string build_id_hex(std::span<const std::uint8_t, 16> id) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s;
  s.reserve(32);
  for (std::uint8_t b : id) {
    s.push_back(kHex[b >> 4]);
    s.push_back(kHex[b & 15]);
  }
  return s;
}

BlobIdentity blob_identity(const blob::BlobHeader& header) {
  return {header.content_version, build_id_hex(std::span<const std::uint8_t, 16>(header.build_id))};
}

std::string content_versions_text(const Content& content) {
  const BlobIdentity motion = blob_identity(content.motion.blob_header());
  const BlobIdentity map = blob_identity(content.map.view().header());
  return "motion v" + std::to_string(motion.content_version) + " build " + motion.build_id + ", map v" +
         std::to_string(map.content_version) + " build " + map.build_id;
}

std::string content_versions_short(const Content& content) {
  return "motion v" + std::to_string(content.motion.blob_header().content_version) + ", map v" +
         std::to_string(content.map.view().header().content_version);
}

}  // namespace kiosk::firmware
