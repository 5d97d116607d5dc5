// Which character the guide is drawn as, from board.toml's `[guide] character`:
//   absent (""): the project's default character, CONTENT/character.blob (the build's
//                data/character makes it), or the mannequin when the content has none or
//                the board's [display] body_over_board / route_over_body ask for the light or
//                outline body (drawn for the mannequin only);
//   "mannequin": the built-in mannequin;
//   a path:      that character blob (tools/charc's output); one that cannot be opened or
//                cannot follow the capture's skeleton fails the boot, naming the file.
#pragma once

#include <filesystem>
#include <string>

#include "core/result.hpp"
#include "firmware/guide/content.hpp"
#include "render/renderer.hpp"

namespace kiosk::firmware {

// What was chosen, for the boot log: "mannequin" or the blob's path.
Result<std::string> choose_character(render::Renderer& renderer, const std::string& setting,
                                     const std::filesystem::path& content_dir, const Content& content);

}  // namespace kiosk::firmware
