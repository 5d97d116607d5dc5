// performer --sheet: a contact sheet (cairo PNG). One row per take, evenly spaced frames; each
// cell shows the stick figure from the front (as the visitor sees the wall map) and from the
// side (wall at the left), the board drawn, the fingertip red while it touches the board, the
// visitor in grey, and the annotated state under it.
#pragma once

#include <string>
#include <vector>

#include "core/result.hpp"
#include "performer/check.hpp"

namespace kiosk::performer {

struct SheetOptions {
  int columns = 8;
  int max_rows = 15;
};

Status write_contact_sheet(const std::string& png_path, const dataset::Dataset& dataset,
                           const std::vector<WorldTake>& takes, const SheetOptions& options = {});

}  // namespace kiosk::performer
