#include "capture_sets.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/run_program.hpp"

namespace kiosk::evaluate {
namespace {

namespace fs = std::filesystem;

Result<std::uint64_t> parse_seed(const std::string& text, const std::string& list) {
  std::uint64_t v = 0;
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18)
    return make_error("--content-seeds: \"" + text + "\" in \"" + list + "\" is not a seed (a whole number)");
  for (char c : text) v = v * 10 + static_cast<std::uint64_t>(c - '0');
  return v;
}

// The program beside this one (the build's bin/ or the install's), else the name for PATH.
std::string sibling_program(const std::string& name) {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path beside = self.parent_path() / name;
    if (fs::exists(beside, ec)) return beside.string();
  }
  return name;
}

// One measure: where it sits in a variant's report and whether larger is worse.
struct Measure {
  const char* name;
  std::vector<const char*> path;
  bool larger_is_worse;
};

const std::vector<Measure>& measures() {
  static const std::vector<Measure> m = {
      {"fingertip_median_mm", {"fingertip_error_mm", "median"}, true},
      {"fingertip_p95_mm", {"fingertip_error_mm", "p95"}, true},
      {"fingertip_max_mm", {"fingertip_error_mm", "max"}, true},
      {"overextended_share", {"overextended_share"}, true},
      {"joint_limit_violations", {"joint_limit_violations"}, true},
      {"wall_penetrations", {"wall_penetrations"}, true},
      {"transition_speed_ratio", {"transition_speed_ratio"}, true},
      {"foot_slide_max_cm", {"foot_slide_max_cm"}, true},
      {"plan_cpu_p99_ms", {"plan_cpu_ms", "p99"}, true},
      {"route_occluded_median", {"view", "route_occluded_share", "median"}, true},
      {"route_occluded_p95", {"view", "route_occluded_share", "p95"}, true},
      {"facing_visitor_share", {"view", "facing_visitor_share", "all"}, false},
  };
  return m;
}

const nlohmann::json* find(const nlohmann::json& j, const std::vector<const char*>& path) {
  const nlohmann::json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
  }
  return at->is_number() ? at : nullptr;
}

}  // namespace

Result<std::vector<std::uint64_t>> parse_seed_list(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(begin, end - begin);
    const std::size_t dash = item.find('-');
    if (dash == std::string::npos) {
      auto s = parse_seed(item, text);
      if (!s) return s.error();
      seeds.push_back(*s);
    } else {
      auto lo = parse_seed(item.substr(0, dash), text), hi = parse_seed(item.substr(dash + 1), text);
      if (!lo) return lo.error();
      if (!hi) return hi.error();
      if (*hi < *lo || *hi - *lo >= 1000)
        return make_error("--content-seeds: range \"" + item + "\" is empty or longer than 1000 seeds");
      for (std::uint64_t s = *lo; s <= *hi; ++s) seeds.push_back(s);
    }
    begin = end + 1;
  }
  return seeds;
}

Result<ScratchFolder> ScratchFolder::make() {
  std::error_code ec;
  fs::path base = fs::temp_directory_path(ec);
  if (ec) base = "/tmp";
  std::string pattern = (base / "evaluate-sets-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr)
    return make_error("evaluate: cannot make a scratch folder in " + base.string());
  return ScratchFolder(pattern);
}

ScratchFolder::~ScratchFolder() {
  if (path_.empty()) return;
  std::error_code ec;
  fs::remove_all(path_, ec);
}

Status build_capture_set(CaptureSet& set, int takes, const std::string& folder) {
  const std::string seed = std::to_string(set.performer_seed);
  const fs::path dir = fs::path(folder) / ("seed-" + seed);
  const std::string log = (fs::path(folder) / ("seed-" + seed + ".log")).string();
  if (Status s = run_program({sibling_program("performer"), "--out", (dir / "capture").string(), "--seed", seed,
                              "--takes", std::to_string(takes)},
                             log);
      !s)
    return make_error("performer seed " + seed + ": " + s.error().message);
  set.motion = (dir / "motion.blob").string();
  if (Status s =
          run_program({sibling_program("mgc"), (dir / "capture" / "dataset.toml").string(), "-o", set.motion}, log);
      !s)
    return make_error("mgc on performer seed " + seed + ": " + s.error().message);
  set.built = true;
  return {};
}

nlohmann::json worst_of(const std::vector<std::string>& names, const std::vector<nlohmann::json>& reports) {
  nlohmann::json worst = nlohmann::json::object();
  for (std::size_t r = 0; r < reports.size(); ++r) {
    if (!reports[r].contains("variants")) continue;
    for (const auto& [variant, v] : reports[r]["variants"].items())
      for (const Measure& m : measures()) {
        const nlohmann::json* value = find(v, m.path);
        if (value == nullptr) continue;
        nlohmann::json& slot = worst[variant][m.name];
        const double x = value->get<double>();
        const bool better = !slot.is_null() &&
                            (m.larger_is_worse ? x <= slot["value"].get<double>() : x >= slot["value"].get<double>());
        if (!better) slot = {{"value", x}, {"set", names[r]}};
      }
  }
  return worst;
}

}  // namespace kiosk::evaluate
