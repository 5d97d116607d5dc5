#include "mapc/load_source.hpp"

#include "mapc/toml_source.hpp"

namespace kiosk::mapsrc {
namespace {
bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}
}  // namespace

Result<MapSource> load_source(const std::string& path, const OsmOptions& osm) {
  if (ends_with(path, ".toml")) return read_map_toml(path);
  for (const char* ext : {".osm", ".osm.bz2", ".osm.gz", ".pbf", ".osm.pbf"})
    if (ends_with(path, ext)) return read_osm(path, osm);
  return make_error(path + ": unknown map source (expected .toml, .osm, .osm.bz2, .osm.gz or .pbf)");
}

}  // namespace kiosk::mapsrc
