// Progress of long work (mgc, preview, evaluate, performer, the speech test set) for a person
// watching: one line on stderr, redrawn in place, only when stderr is a terminal. In a pipe, a
// log, CI or a test the program stays quiet, so what it prints is only its results and errors.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace kiosk::cli {

// Whether the file (stderr by default) is a terminal.
bool is_terminal(std::FILE* file = stderr);

class Progress {
 public:
  // Active when stderr is a terminal.
  explicit Progress(std::string label);
  // For tests: draw on `out` when `active`.
  Progress(std::string label, std::FILE* out, bool active);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();  // ends the line when something was drawn

  bool active() const { return active_; }
  // "label: done/total (pc %)", redrawn at most every 100 ms and on the last step.
  void update(long done, long total);
  // "label: text" in place (a phase: "distances", "quantising").
  void step(const std::string& text);
  // Ends the line now (before printing something else).
  void finish();

 private:
  void draw(const std::string& text, bool force);

  std::string label_;
  std::FILE* out_;
  bool active_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace kiosk::cli
