// Fuzzes the annotation readers: the same bytes as Anvil XML and as CSV. Each gives tracks or an
// error; accepted tracks are sorted and non-overlapping, and Anvil output parses again.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "capture/annotation.hpp"

namespace {

void check(const kiosk::capture::Annotation& a) {
  for (const auto& track : a.tracks) {
    for (std::size_t i = 0; i < track.elements.size(); ++i) {
      const auto& e = track.elements[i];
      if (!(e.end_s > e.start_s)) std::abort();
      if (i > 0 && e.start_s < track.elements[i - 1].end_s) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  kiosk::Result<kiosk::capture::Annotation> anvil = kiosk::capture::parse_anvil(text, "fuzz.anvil");
  if (anvil.ok()) {
    check(*anvil);
    if (!kiosk::capture::parse_anvil(kiosk::capture::format_anvil(*anvil), "fuzz-rewritten.anvil").ok()) std::abort();
  } else if (anvil.error().message.empty()) {
    std::abort();
  }
  kiosk::Result<kiosk::capture::Annotation> csv = kiosk::capture::parse_annotation_csv(text, "fuzz.csv");
  if (csv.ok()) check(*csv);
  return 0;
}
