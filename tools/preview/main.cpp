// preview: what the projector would throw on the wall, without the box (issue 7).
//
//   preview --motion M --map P --from A --to B [--visitor X,Z] [--variant full|no-correction|ik-only|all]
//           [--body-over-board solid|light|outline] [--route-over-body]
//           [--poster PNG] [--size WxH] [--every N] [--max-frames N] -o|--out DIR
//   preview --motion M --map P --sheet B,B,... [--sheet-visitor X,Z ...] [--sheet-frames N] [...] -o DIR
//   preview --bvh FILE [--poster PNG] [--at X,Z] [--yaw DEG] [--scale S] [--size WxH]
//           [--every N] [--max-frames N] -o|--out DIR
//
// The first plays a planned route explanation (runtime/planner over runtime/map), the second
// lays several routes and visitor positions out on one contact sheet (DIR/sheet.png), the third
// plays a raw capture clip. The first and the third write DIR/frame_NNNNN.png, DIR/contact.png
// and DIR/preview.mp4 (when ffmpeg is installed). See README.md.
#include <cstdio>

#include "cli/cli.hpp"

#include "bvh_preview.hpp"
#include "options.hpp"
#include "route_preview.hpp"
#include "route_sheet.hpp"

int main(int argc, char** argv) {
  kiosk::preview::Options options;
  kiosk::cli::Parser cli("preview", "what the projector would throw on the wall, without the box");
  kiosk::preview::declare_options(cli, options);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  if (auto s = kiosk::preview::check_modes(cli, options); !s) return cli.usage_error(s.error().message);
  if (!options.route_mode()) return kiosk::preview::run_bvh_preview(options);
  return options.sheet_mode() ? kiosk::preview::run_route_sheet(options) : kiosk::preview::run_route_preview(options);
}
