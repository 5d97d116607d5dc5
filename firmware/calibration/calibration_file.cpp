#include "firmware/calibration/calibration_file.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "config/toml_reader.hpp"
#include "core/file_io.hpp"
#include "render/registration.hpp"

namespace kiosk::firmware {
namespace {

using config::TomlReader;

constexpr std::size_t kMaxCalibrationBytes = 64 << 10;

std::array<render::PlacedMark, 4> placed_marks(const CalibrationRecord& r, const Eigen::Vector2d& lower_left,
                                               const Eigen::Vector2d& px_scale) {
  std::array<render::PlacedMark, 4> m;
  for (int i = 0; i < 4; ++i)
    m[i] = {r.marks[i].name, lower_left + r.marks[i].board_m, r.marks[i].px.cwiseProduct(px_scale)};
  return m;
}

Status read_mark(TomlReader& r, const toml::table& t, std::size_t i, CalibrationRecord& c) {
  TomlReader m = r.nested(t, "mark[" + std::to_string(i) + "]");
  CalibrationRecord::Mark& mark = c.marks[i];
  mark.name = m.string("name", "");
  if (m.ok() && (mark.name.empty() || mark.name.size() > 64))
    m.fail(&t, "name", "missing or longer than 64 characters (the name printed beside the mark)");
  const std::vector<double> board = m.numbers("board_m", {NAN, NAN}, 2);
  const std::vector<double> px = m.numbers("px", {NAN, NAN}, 2);
  mark.board_m = {board[0], board[1]};
  mark.px = {px[0], px[1]};
  if (m.ok() && !(mark.board_m.allFinite() && mark.px.allFinite()))
    m.fail(&t, "board_m", "every mark needs board_m = [u, v] and px = [x, y]");
  const double limit_px = 8.0 * std::max(c.image_width_px, c.image_height_px);
  if (m.ok() && (mark.px.cwiseAbs().maxCoeff() > limit_px))
    m.fail(&t, "px", "further than 8 images off the projector image");
  if (m.ok() && (mark.board_m.x() < 0 || mark.board_m.y() < 0 || mark.board_m.x() > c.board_width_m ||
                 mark.board_m.y() > c.board_height_m))
    m.fail(&t, "board_m", "not on the board (0..board_width_m, 0..board_height_m)");
  if (!m.ok()) return m.error();
  return {};
}

// For messages: six decimals at most, trailing zeros off, one decimal kept ("1.5", "612.0").
std::string number(double v) {
  char t[40];
  std::snprintf(t, sizeof t, "%.6f", v);
  std::string s = t;
  while (s.size() > 2 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return s;
}

// For the file: the shortest text that reads back as exactly this double, as a TOML float.
std::string exact_number(double v) {
  char t[40];
  const auto [end, ec] = std::to_chars(t, t + sizeof t, v);
  std::string s(t, ec == std::errc() ? end : t);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

Result<CalibrationRecord> parse_calibration(std::string_view toml_text, const std::string& source_name) {
  auto root = config::parse_toml(toml_text, source_name);
  if (!root) return root.error();
  TomlReader r(*root, source_name);
  CalibrationRecord c;
  const double version = r.required_number("calibration.version", {1, 1e9});
  if (r.ok() && version != kCalibrationFileVersion)
    r.fail(root->at_path("calibration.version").node(), "calibration.version",
           "version " + number(version) + " is not one this program reads (" + std::to_string(kCalibrationFileVersion) +
               ")");
  c.board_width_m = r.required_number("calibration.board_width_m", {0.05, 50});
  c.board_height_m = r.required_number("calibration.board_height_m", {0.05, 50});
  c.image_width_px = static_cast<int>(r.required_number("calibration.image_width_px", {16, 16384}));
  c.image_height_px = static_cast<int>(r.required_number("calibration.image_height_px", {16, 16384}));
  const std::vector<const toml::table*> marks = r.tables("mark");
  if (r.ok() && marks.size() != 4)
    r.fail(root->at_path("mark").node(), "mark",
           "needs exactly 4 [[mark]] tables, has " + std::to_string(marks.size()));
  for (std::size_t i = 0; r.ok() && i < marks.size(); ++i)
    if (Status s = read_mark(r, *marks[i], i, c); !s) return s.error();
  if (r.ok()) r.refuse_unread_keys();
  if (!r.ok()) return r.error();
  // The placement must still solve (a hand-edited file may not).
  if (auto h = render::solve_mark_homography(placed_marks(c, Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones())); !h)
    return make_error(source_name + ": " + h.error().message);
  return c;
}

std::string calibration_text(const CalibrationRecord& c) {
  std::string t =
      "# guide-kiosk projector calibration (firmware/calibration/README.md); made on site with the buttons\n"
      "[calibration]\nversion = " +
      std::to_string(kCalibrationFileVersion) + "\nboard_width_m = " + exact_number(c.board_width_m) +
      "\nboard_height_m = " + exact_number(c.board_height_m) +
      "\nimage_width_px = " + std::to_string(c.image_width_px) +
      "\nimage_height_px = " + std::to_string(c.image_height_px) + "\n";
  for (const CalibrationRecord::Mark& m : c.marks) {
    std::string name;  // a TOML basic string: quotes, backslashes and control characters escaped
    for (char ch : m.name) {
      const auto u = static_cast<unsigned char>(ch);
      if (ch == '"' || ch == '\\') {
        name += std::string("\\") + ch;
      } else if (u < 0x20 || u == 0x7f) {
        char esc[8];
        std::snprintf(esc, sizeof esc, "\\u%04x", u);
        name += esc;
      } else {
        name += ch;
      }
    }
    t += "\n[[mark]]\nname = \"" + name + "\"\nboard_m = [" + exact_number(m.board_m.x()) + ", " +
         exact_number(m.board_m.y()) + "]\npx = [" + exact_number(m.px.x()) + ", " + exact_number(m.px.y()) + "]\n";
  }
  return t;
}

Result<std::optional<CalibrationRecord>> load_calibration(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec) && !ec) return std::optional<CalibrationRecord>();
  auto text = read_file_text(file.string(), kMaxCalibrationBytes);
  if (!text) return text.error();
  auto record = parse_calibration(*text, file.string());
  if (!record) return record.error();
  return std::optional<CalibrationRecord>(std::move(*record));
}

std::string board_mismatch(const CalibrationRecord& r, double board_width_m, double board_height_m) {
  if (std::abs(r.board_width_m - board_width_m) <= 1e-3 && std::abs(r.board_height_m - board_height_m) <= 1e-3)
    return {};
  return "the calibration was made for a board of " + number(r.board_width_m) + " x " + number(r.board_height_m) +
         " m, the content's board is " + number(board_width_m) + " x " + number(board_height_m) + " m";
}

Result<render::ProjectorCalibration> projector_calibration(const CalibrationRecord& r,
                                                           const render::BoardGeometry& board, int width_px,
                                                           int height_px) {
  const Eigen::Vector2d scale(static_cast<double>(width_px) / r.image_width_px,
                              static_cast<double>(height_px) / r.image_height_px);
  return render::calibration_from_marks(board, placed_marks(r, board.lower_left_wall_m, scale), width_px, height_px);
}

}  // namespace kiosk::firmware
