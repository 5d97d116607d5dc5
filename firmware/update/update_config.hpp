// Where the content slots live and what the installer trusts. The appliance fills this from its
// board.toml; kiosk-update from its command line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "firmware/update/slot_state.hpp"
#include "update/bundle_format.hpp"
#include "update/firmware_version.hpp"

namespace kiosk::update {

struct UpdateConfig {
  std::filesystem::path data_dir;         // slots in <data_dir>/content/{a,b}, state beside them
  std::filesystem::path factory_content;  // the content shipped with the firmware (may be empty)
  std::vector<PublicKey> trusted_keys;    // several, so a key can be rotated
  FirmwareVersion firmware_version;       // compared with a bundle's min-firmware
  bool allow_rollback_bundles = false;    // accept a lower version when signed as a rollback
  std::uint32_t max_trial_runs = 3;       // runs on new content without a health check, then fall back

  std::filesystem::path content_root() const { return data_dir / "content"; }
  std::filesystem::path state_path() const { return content_root() / "state"; }
  std::filesystem::path slot_dir(Slot slot) const {
    return slot == Slot::factory ? factory_content : content_root() / slot_name(slot);
  }
};

}  // namespace kiosk::update
