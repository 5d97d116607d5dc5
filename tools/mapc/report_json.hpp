// The compile report as JSON (mapc --json): nodes, edges, destinations [{id, name_en,
// name_ja, reachable}], unreachable [ids], board_m [w, h], ground_m_per_board_m.
#pragma once

#include <string>

#include "mapc/compile.hpp"

namespace kiosk::mapsrc {

std::string report_json(const CompileReport& report);

}  // namespace kiosk::mapsrc
