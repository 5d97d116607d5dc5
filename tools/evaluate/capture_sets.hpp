// Several capture sets in one evaluate run (issue 22: hold the goals on capture sessions not
// tuned on). A set is a motion blob given with --motion, or one built for a performer seed
// (--content-seeds 7,8,...): the performer writes its takes and mgc compiles them, the same
// programs and options as the default content's build (data/motion/CMakeLists.txt), in a
// temporary folder removed afterwards. worst_of() gathers, per variant, each measure's worst
// over the sets and which set it came from.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk::evaluate {

struct CaptureSet {
  std::string name;    // the blob's path, or "performer seed N"
  std::string motion;  // the blob to evaluate
  std::uint64_t performer_seed = 0;
  bool built = false;  // made here (by seed)
};

// "7,8,11" or "7-16" or a mix ("1,7-9") into seeds; an error names what is wrong.
Result<std::vector<std::uint64_t>> parse_seed_list(const std::string& text);

// A scratch folder for the built sets; removes itself and what is in it.
class ScratchFolder {
 public:
  static Result<ScratchFolder> make();
  ScratchFolder(ScratchFolder&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  ScratchFolder& operator=(ScratchFolder&&) = delete;
  ~ScratchFolder();
  const std::string& path() const { return path_; }

 private:
  explicit ScratchFolder(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

// Runs performer (--seed S --takes T) and mgc beside this program's binary (or from PATH) into
// `folder`; sets set.motion. The programs' output goes to a log in the folder, named in errors.
Status build_capture_set(CaptureSet& set, int takes, const std::string& folder);

// {variant: {measure: {"value": worst, "set": name}}} over the reports (each evaluate's
// single-set report, with "variants").
nlohmann::json worst_of(const std::vector<std::string>& names, const std::vector<nlohmann::json>& reports);

}  // namespace kiosk::evaluate
