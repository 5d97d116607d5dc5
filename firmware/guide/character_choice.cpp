#include "firmware/guide/character_choice.hpp"

#include "character/character_view.hpp"
#include "core/file_io.hpp"

namespace kiosk::firmware {

Result<std::string> choose_character(render::Renderer& renderer, const std::string& setting,
                                     const std::filesystem::path& content_dir, const Content& content) {
  if (setting == "mannequin") return std::string("mannequin");
  const bool by_default = setting.empty();
  const std::filesystem::path path = by_default ? content_dir / "character.blob" : std::filesystem::path(setting);
  if (by_default && !std::filesystem::exists(path)) return std::string("mannequin");
  // A board that asks for the light / outline body (drawn for the mannequin only) keeps the
  // mannequin unless it names a character too, which the renderer then refuses with the reason.
  if (by_default && !renderer.config().body_over_board.plain()) return std::string("mannequin");
  auto file = MappedFile::open(path.string());
  if (!file) return file.error();
  auto view = character::CharacterView::open(file->bytes(), path.string());
  if (!view) return view.error();
  // The renderer copies what it draws; the mapping may go when this returns.
  if (Status s = renderer.use_character(*view, content.motion.skeleton(), content.motion.fingertip_joint()); !s)
    return make_error(path.string() + ": " + s.error().message);
  return path.string();
}

}  // namespace kiosk::firmware
