#include "map/registration_names.hpp"

#include <cmath>
#include <limits>

namespace kiosk::map {
namespace {

// -1, 0 or 1: in the first, middle or last third of [0, extent].
int third(float at, float extent) { return at < extent / 3 ? -1 : (at > 2 * extent / 3 ? 1 : 0); }

const char* place_name(int column, int row) {
  static const char* names[3][3] = {
      {"lower-left", "bottom", "lower-right"}, {"left", "centre", "right"}, {"upper-left", "top", "upper-right"}};
  return names[row + 1][column + 1];
}

}  // namespace

std::string registration_mark_name(std::size_t index, const RegistrationMark& mark, float board_width_m,
                                   float board_height_m) {
  const std::string letter =
      index < 26 ? std::string(1, static_cast<char>('A' + index)) : "M" + std::to_string(index + 1);
  return letter + " " + place_name(third(mark.u_m, board_width_m), third(mark.v_m, board_height_m));
}

std::optional<std::array<std::size_t, 4>> corner_registration_marks(std::span<const RegistrationMark> marks,
                                                                    float board_width_m, float board_height_m) {
  if (marks.size() < 4) return std::nullopt;
  const float corner_u[4] = {0, board_width_m, board_width_m, 0};
  const float corner_v[4] = {0, 0, board_height_m, board_height_m};
  std::array<std::size_t, 4> chosen{};
  for (int c = 0; c < 4; ++c) {
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < marks.size(); ++i) {
      bool taken = false;
      for (int k = 0; k < c; ++k) taken = taken || chosen[k] == i;
      const float d = std::hypot(marks[i].u_m - corner_u[c], marks[i].v_m - corner_v[c]);
      if (!taken && d < best) best = d, chosen[c] = i;
    }
  }
  return chosen;
}

}  // namespace kiosk::map
