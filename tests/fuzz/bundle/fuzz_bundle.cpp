// Fuzz target: the bundle parser on arbitrary bytes. Header, manifest and blob streaming must
// refuse bad input with an error, never crash, hang or read out of bounds: the input is tried
// unverified (inspect, as `bundle info` does, then every blob streamed and hashed), with a key
// (the signature check), and as bare manifest text.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "update/bundle_reader.hpp"
#include "update/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kiosk::update;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  auto inspected = BundleReader::inspect(std::make_unique<MemorySource>(bytes, "fuzz.bundle"));
  if (inspected) {
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < inspected->manifest().blobs.size(); ++i)
      (void)inspected->stream_blob(i, [&](std::span<const std::byte> chunk) {
        total += chunk.size();
        return kiosk::Status{};
      });
  }
  static const PublicKey key{};  // the all-zero key: no real signature matches it
  (void)BundleReader::open(std::make_unique<MemorySource>(bytes, "fuzz.bundle"), std::span(&key, 1));
  (void)parse_manifest(std::string_view(reinterpret_cast<const char*>(data), size), 128, "fuzz.manifest");
  return 0;
}
