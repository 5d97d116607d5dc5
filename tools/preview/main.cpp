// preview: what the projector would throw on the wall, without the box (issue 7).
//
//   preview --motion M --map P --from A --to B [--visitor X,Z] [--variant full|no-correction|ik-only|all]
//           [--poster PNG] [--size WxH] [--every N] [--max-frames N] -o|--out DIR
//   preview --bvh FILE [--poster PNG] [--at X,Z] [--yaw DEG] [--scale S] [--size WxH]
//           [--every N] [--max-frames N] -o|--out DIR
//
// The first plays a planned route explanation (runtime/planner over runtime/map), the second a
// raw capture clip. Both write DIR/frame_NNNNN.png, DIR/contact.png and DIR/preview.mp4 (when
// ffmpeg is installed). See README.md.
#include <cstdio>

#include "cli/cli.hpp"

#include "bvh_preview.hpp"
#include "options.hpp"
#include "route_preview.hpp"

int main(int argc, char** argv) {
  kiosk::preview::Options options;
  kiosk::cli::Parser cli("preview", "what the projector would throw on the wall, without the box");
  kiosk::preview::declare_options(cli, options);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  if (auto s = kiosk::preview::check_modes(cli, options); !s) return cli.usage_error(s.error().message);
  return options.route_mode() ? kiosk::preview::run_route_preview(options) : kiosk::preview::run_bvh_preview(options);
}
