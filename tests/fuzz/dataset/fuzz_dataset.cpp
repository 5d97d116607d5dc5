// Fuzzes the dataset.toml parser: any bytes give a Dataset or an Error, never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dataset/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  kiosk::dataset::LoadOptions options;
  options.require_files = false;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto d = kiosk::dataset::parse_dataset(text, "fuzz.toml", "/data", options);
  if (d) (void)kiosk::dataset::format_dataset(*d);
  return 0;
}
