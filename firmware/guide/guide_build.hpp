// A hot swap of content, the Guide's side: everything the appliance runs that is derived from
// one content, built off the tick thread (the update's loader thread) so that taking it is a
// pointer exchange: the content (blobs mapped and validated, every destination planned), the
// Guide over it (player, state machine, scene strings, button roles, lamps), every leg
// sentence synthesised, the speech grammar's recogniser for the new map, and the printed map's
// image decoded. The renderer is the board's and stays: content whose skeleton or board
// geometry differs from the running renderer's runs from the next boot instead.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "firmware/board/board_config.hpp"
#include "firmware/guide/guide.hpp"
#include "render/image_io/png_image.hpp"
#include "speech/recognizer.hpp"

namespace kiosk::firmware {

struct GuideBuild {
  std::unique_ptr<Guide> guide;
  std::unique_ptr<speech::Recognizer> recognizer;  // null: the board does not listen
  std::unique_ptr<render::Image> poster;           // null: none shown or the content has none
  std::vector<std::string> strings;                // every string the scene can show
  std::uint64_t version = 0;                       // the content's, from its slot
  std::string slot;
  double build_s = 0;  // wall time the loader took
};

// What the running renderer was made for (appliance_boot.cpp: skeleton and board geometry).
struct RendererFit {
  Skeleton skeleton;
  float board_width_m = 0, board_height_m = 0, board_lower_edge_m = 0;
  static RendererFit of(const Content& content);
};

struct GuideBuildOptions {
  const RendererFit* renderer = nullptr;  // null: not checked
  bool speech = false;                    // make the recogniser for the new map
  bool poster = false;                    // decode poster.png (at most display_width_px wide)
  double voice_timeout_s = 60;            // longest wait for the leg sentences
};

// Why `next` cannot run on a renderer made for `fit` (empty: it can).
std::string needs_restart(const RendererFit& fit, const Content& next);

// Loads DIR and builds everything above; null (no error) when the content needs a restart.
Result<std::unique_ptr<GuideBuild>> build_guide(const std::filesystem::path& dir, const BoardConfig& board,
                                                GuideObserver& observer, const GuideBuildOptions& options);

}  // namespace kiosk::firmware
