#include "mapc/report_json.hpp"

#include <nlohmann/json.hpp>

namespace kiosk::mapsrc {

std::string report_json(const CompileReport& r) {
  nlohmann::ordered_json j;
  j["nodes"] = r.nodes;
  j["edges"] = r.edges;
  j["destinations"] = nlohmann::ordered_json::array();
  for (const auto& d : r.destinations)
    j["destinations"].push_back(
        {{"id", d.id}, {"name_en", d.name_en}, {"name_ja", d.name_ja}, {"reachable", d.reachable}});
  j["unreachable"] = r.unreachable;
  j["board_m"] = {r.board_w_m, r.board_h_m};
  j["ground_m_per_board_m"] = r.ground_m_per_board_m;
  // Invalid UTF-8 from a source file is replaced, never thrown on.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace kiosk::mapsrc
