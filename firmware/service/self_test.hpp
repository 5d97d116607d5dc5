// `guide-appliance --self-test [--board BOARD.toml] [--content DIR] [--report FILE]`: the board's
// real backends opened through board/ (the one wiring point), each device on its own so that one
// missing device fails its part only, and for a few seconds (SelfTestTimes):
//   display     the calibration test pattern (runtime/render) with the readings over it;
//               ok when presentation_stats() counts frames shown
//   speaker     a 1 kHz tone for 1 s (listen for it)
//   microphone  its RMS and peak level (dBFS) over 1 s after the tone, on the wall as text and bar
//   depth       frames through the tracker: the nearest person marked on the wall, or "nobody seen"
//   buttons     which input lines changed during the test
// The report (stdout; JSON with --report) says per part ok / failed (why) / absent. The sim
// board needs --scenario (its visitor, its microphone's clips) and may take --fast and
// --frames-out DIR (the frames as PNG, the speaker's recording as voice.wav).
#pragma once

#include "firmware/appliance.hpp"

namespace kiosk::firmware {

// The exit code: 0 every part the board has worked, 1 one failed or the board could not be read.
int run_self_test(const ApplianceOptions& options);

}  // namespace kiosk::firmware
