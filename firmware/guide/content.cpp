#include "firmware/guide/content.hpp"

namespace kiosk::firmware {

Result<Content> load_content(const std::filesystem::path& dir) {
  auto motion = motion::MotionDatabase::open_file((dir / "motion.blob").string());
  if (!motion) return motion.error();
  auto map_file = map::MapFile::open((dir / "map.blob").string());
  if (!map_file) return map_file.error();
  if (Status same = planner::check_same_board(map_file->view(), *motion); !same) return same.error();
  Content c{std::move(*motion), std::move(*map_file), {}, {}, {}, {}};
  const map::MapView& map = c.map.view();
  if (map.destinations().empty()) return make_error(map.name() + ": no destinations: nothing to choose from");
  c.routes.resize(map.destinations().size());
  for (std::uint32_t d = 0; d < c.routes.size(); ++d) {
    if (Status s = planner::explain_route(map, map::kNone, d, c.routes[d]); !s) return s.error();
    c.names_en.emplace_back(map.text(map.destinations()[d].name_en));
    c.names_ja.emplace_back(map.text(map.destinations()[d].name_ja));
  }
  if (std::filesystem::exists(dir / "poster.png")) c.poster_png = dir / "poster.png";
  return c;
}

}  // namespace kiosk::firmware
