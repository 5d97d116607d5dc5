// Fuzz target for the blob container reader: any bytes must give a report or an error, never a
// crash, an out-of-bounds read or an unbounded allocation.
#include <cstdint>
#include <cstring>
#include <vector>

#include "blob/reader.hpp"
#include "blob/strings.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Copy into 8-byte aligned memory, as a mapped file would be.
  std::vector<std::uint64_t> storage((size + 7) / 8);
  if (size > 0) std::memcpy(storage.data(), data, size);
  std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(storage.data()), size);

  kiosk::blob::BlobReport report = kiosk::blob::inspect(bytes, "fuzz.blob");
  auto view = kiosk::blob::BlobView::open(bytes, "fuzz.blob");
  if (!view) return 0;
  for (const auto& entry : view->sections()) {
    auto floats = view->array<float>(entry.tag);
    volatile float sink = 0;
    if (floats)
      for (float f : *floats) sink = sink + f;
    auto chars = view->array<char>(entry.tag);
    if (chars && !chars->empty()) (void)kiosk::blob::string_at(*chars, static_cast<std::uint32_t>(chars->size() / 2));
  }
  return 0;
}
