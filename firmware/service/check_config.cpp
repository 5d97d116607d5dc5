#include "firmware/service/check_config.hpp"

#include <cstdio>

#include "firmware/board/board_config.hpp"
#include "firmware/calibration/calibration_file.hpp"
#include "firmware/guide/guide.hpp"
#include "firmware/service/content_versions.hpp"

namespace kiosk::firmware {
namespace {

class NoObserver final : public GuideObserver {
 public:
  void state_entered(std::uint64_t, GuideState) override {}
  void route_started(std::uint64_t, int, int) override {}
  void leg_traced(int, double) override {}
  void route_completed() override {}
  void request_decided(std::uint64_t, int, float) override {}
};

// A file board.toml names that must be there (and be a file).
void check_named_file(const BoardConfig& b, const char* key, const std::filesystem::path& file, ConfigCheck& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    out.errors.push_back(b.source.string() + ": " + key + ": " + file.string() +
                         (std::filesystem::exists(file, ec) ? ": not a regular file" : ": no such file"));
}

void check_update_files(const BoardConfig& b, ConfigCheck& out) {
  const BoardUpdateConfig& u = b.update;
  if (u.data_dir.empty()) return out.notes.push_back("updates: off");
  for (const auto& key : u.keys) check_named_file(b, "update.keys", key, out);
  if (!u.ca.empty()) check_named_file(b, "update.ca", u.ca, out);
  if ((!u.inbox.empty() || u.usb || !u.url.empty()) && u.keys.empty())
    out.errors.push_back(b.source.string() + ": update.keys: none (no bundle could ever be trusted)");
  out.notes.push_back("updates: slots in " + u.data_dir.string() +
                      (u.inbox.empty() ? "" : ", inbox " + u.inbox.string()) + (u.usb ? ", USB" : "") +
                      (u.url.empty() ? "" : ", channel " + u.url));
}

// Every destination has a route (load_content planned them all); none may be empty.
void check_routes(const Content& c, const std::filesystem::path& dir, ConfigCheck& out) {
  std::size_t planned = 0;
  for (std::size_t d = 0; d < c.routes.size(); ++d) {
    if (!c.routes[d].segments.segments.empty()) {
      ++planned;
      continue;
    }
    const std::string name = d < c.names_en.size() ? c.names_en[d] : "#" + std::to_string(d);
    out.errors.push_back((dir / "map.blob").string() + ": destination " + name + ": no route planned from the board");
  }
  out.notes.push_back("routes: " + std::to_string(planned) + " of " + std::to_string(c.routes.size()) +
                      " destinations planned");
}

// The saved projector calibration: readable, and made for this content's board size (else the
// box boots into the recalibration prompt).
void check_calibration(const BoardConfig& b, const Content& c, ConfigCheck& out) {
  const std::filesystem::path& file = b.calibration.file;
  auto saved = load_calibration(file);
  if (!saved) return out.errors.push_back(saved.error().message);
  if (!saved->has_value())
    return out.notes.push_back("calibration: none saved in " + file.string() + " (default framing)");
  const map::BoardRecord& board = c.map.view().board();
  if (const std::string why = board_mismatch(**saved, board.width_m, board.height_m); !why.empty())
    return out.errors.push_back(file.string() + ": " + why + ": the box will ask for a recalibration");
  out.notes.push_back("calibration: " + file.string());
}

}  // namespace

ConfigCheck check_config(const std::filesystem::path& board_file, const std::filesystem::path& content_dir) {
  ConfigCheck out;
  auto board = load_board_config(board_file);
  if (!board) {
    out.errors.push_back(board.error().message);
    return out;
  }
  const BoardConfig& b = *board;
  out.notes.push_back("board: " + board_file.string() + " (\"" + b.name + "\"): display " + b.display_backend +
                      ", input " + b.input_backend + ", output " + b.output_backend + ", depth " + b.depth_backend +
                      ", audio " + b.audio_capture_backend + "/" + b.audio_playback_backend);
  check_update_files(b, out);
  std::error_code ec;
  if (!std::filesystem::is_directory(content_dir, ec)) {
    out.errors.push_back(content_dir.string() + ": not a content folder (no such directory)");
    return out;
  }
  auto content = load_content(content_dir);
  if (!content) {
    out.errors.push_back(content.error().message);
    return out;
  }
  out.notes.push_back("content: " + content_dir.string() + ": " + content_versions_text(*content));
  check_routes(*content, content_dir, out);
  check_calibration(b, *content, out);
  NoObserver observer;
  auto guide = Guide::create(std::make_unique<Content>(std::move(*content)), b, observer);
  if (!guide) out.errors.push_back(b.source.string() + ": " + guide.error().message);
  return out;
}

int run_check_config(const std::filesystem::path& board, const std::filesystem::path& content) {
  const ConfigCheck check = check_config(board, content);
  for (const std::string& n : check.notes) std::printf("%s\n", n.c_str());
  for (const std::string& e : check.errors) std::fprintf(stderr, "guide-appliance: %s\n", e.c_str());
  std::printf("%s\n", check.ok() ? "config OK" : "config has errors");
  return check.ok() ? 0 : 1;
}

}  // namespace kiosk::firmware
