// The names of the poster's registration marks, so that what mapc prints beside each mark and
// what the appliance's calibration shows on the wall agree: a letter by the mark's place in
// the blob (A, B, ...) and where it sits on the board ("A lower-left", "E top"). The four marks
// nearest the board's corners are the ones a calibration places (corner_registration_marks).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "map/map_format.hpp"

namespace kiosk::map {

// "A lower-left", "B lower-right", "C upper-right", "D upper-left", "E top", "F centre", ...:
// the letter is 'A' + index (then "M27" past Z), the place is by thirds of the board.
std::string registration_mark_name(std::size_t index, const RegistrationMark& mark, float board_width_m,
                                   float board_height_m);

// The indices of the marks nearest the board's lower-left, lower-right, upper-right and
// upper-left corners (in that order, four different marks), or none with fewer than 4 marks.
std::optional<std::array<std::size_t, 4>> corner_registration_marks(std::span<const RegistrationMark> marks,
                                                                    float board_width_m, float board_height_m);

}  // namespace kiosk::map
