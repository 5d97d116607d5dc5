// Firmware versions as dotted numbers ("1.4.0"), compared component by component; a missing
// component counts as 0 ("1.4" == "1.4.0").
#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace kiosk::update {

struct FirmwareVersion {
  std::vector<std::uint32_t> parts;  // at most 4

  std::string text() const;
  std::strong_ordering operator<=>(const FirmwareVersion& other) const;
  bool operator==(const FirmwareVersion& other) const { return (*this <=> other) == 0; }
};

Result<FirmwareVersion> parse_firmware_version(std::string_view text);

}  // namespace kiosk::update
