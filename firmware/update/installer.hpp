// Installing a bundle into the inactive slot, the way RAUC installs a slot: verify the bundle
// (signature, then each blob's hash as it streams), refuse downgrades, replays and too-new
// content, write every blob into the slot as NAME.part, fsync, rename, check the content with
// the runtime's readers (every route planned), write the slot manifest, then switch by writing
// the state file (temp, fsync, rename, folder fsync). Until that rename the running content and
// the state are untouched; a kill at any point leaves the old content or the new, never a mix.
// Memory stays bounded whatever the bundle's size: a 1 MiB stream buffer, and the check reads the
// mapped blobs through a ResidentWindow (pages handed back every 256 KiB): ~14 MB peak.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/result.hpp"
#include "update/content_check.hpp"
#include "firmware/update/update_config.hpp"

namespace kiosk::update {

struct Installed {
  Slot slot = Slot::a;
  std::uint64_t version = 0;
  ContentFacts facts;
};

// `source` says where the bundle came from ("inbox:FILE", "http:URL"); it goes into the state's
// last attempt, which records refusals as well (the content itself is untouched by a refusal).
Result<Installed> install_bundle(const UpdateConfig& config, const std::filesystem::path& bundle,
                                 const std::string& source);

}  // namespace kiosk::update
