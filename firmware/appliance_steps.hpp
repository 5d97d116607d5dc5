// Boot's steps that run after the first frame (appliance_boot.cpp), called by the loop
// (appliance_run.cpp). Private to firmware/.
#pragma once

#include "firmware/appliance_parts.hpp"

namespace kiosk::firmware {

// What the renderer and the tracker are made from (boot; the self-test makes its own alike).
render::RendererConfig renderer_config(const map::BoardRecord& board, const BoardConfig& config);
tracking::TrackerSettings tracker_settings(const BoardConfig& config);

// The recogniser and its worker, published to the tick when ready.
void start_speech(ApplianceParts& parts);
// The printed map's image, decoded on its own thread (joined before the warm-up).
void start_poster_loader(ApplianceParts& parts);

}  // namespace kiosk::firmware
