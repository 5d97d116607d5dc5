#include "cli/progress.hpp"

#include <unistd.h>

namespace kiosk::cli {

bool is_terminal(std::FILE* file) { return ::isatty(::fileno(file)) == 1; }

Progress::Progress(std::string label) : Progress(std::move(label), stderr, is_terminal(stderr)) {}

Progress::Progress(std::string label, std::FILE* out, bool active)
    : label_(std::move(label)), out_(out), active_(active) {}

Progress::~Progress() { finish(); }

void Progress::update(long done, long total) {
  if (!active_) return;
  const int percent = total > 0 ? static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total)) : 0;
  draw(std::to_string(done) + "/" + std::to_string(total) + " (" + std::to_string(percent) + " %)", done >= total);
}

void Progress::step(const std::string& text) {
  if (active_) draw(text, true);
}

void Progress::draw(const std::string& text, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  // \r and "erase to the end of the line": the line is redrawn in place.
  std::fprintf(out_, "\r%s: %s\033[K", label_.c_str(), text.c_str());
  std::fflush(out_);
  drawn_ = true;
}

void Progress::finish() {
  if (!drawn_) return;
  std::fputc('\n', out_);
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace kiosk::cli
