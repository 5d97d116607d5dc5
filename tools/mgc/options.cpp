// Parsing mgc's arguments.
#include "mgc/options.hpp"

#include <charconv>

namespace kiosk::mgc {

namespace {

Result<double> number(const std::string& flag, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (...) {
  }
  return make_error("mgc: " + flag + ": expected a number, got \"" + text + "\"");
}

}  // namespace

Result<CommandLine> parse_command_line(const std::vector<std::string>& args) {
  CommandLine c;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> Result<std::string> {
      if (i + 1 >= args.size()) return make_error("mgc: " + a + " needs a value");
      return args[++i];
    };
    auto numeric = [&]() -> Result<double> {
      auto v = value();
      if (!v) return v.error();
      return number(a, *v);
    };
    if (a == "-o" || a == "--output" || a == "--report") {
      auto v = value();
      if (!v) return v.error();
      (a == "--report" ? c.report : c.output) = *v;
    } else if (a == "--align-2d") {
      c.compile.distance.align_2d = true;
    } else if (a == "--joint-weight") {
      auto v = value();
      if (!v) return v.error();
      const auto eq = v->find('=');
      if (eq == std::string::npos) return make_error("mgc: --joint-weight: expected NAME=W, got \"" + *v + "\"");
      auto w = number(a, v->substr(eq + 1));
      if (!w) return w.error();
      c.compile.joint_weights[v->substr(0, eq)] = *w;
    } else if (a == "--threads" || a == "--window" || a == "--min-jump" || a == "--threshold-m" ||
               a == "--threshold-quantile" || a == "--max-fingertip-error-mm" || a == "--content-version") {
      auto v = numeric();
      if (!v) return v.error();
      if (a == "--threads") c.compile.distance.threads = static_cast<int>(*v);
      if (a == "--window") c.compile.distance.window_frames = static_cast<int>(*v);
      if (a == "--min-jump") c.compile.distance.min_jump_frames = static_cast<int>(*v);
      if (a == "--threshold-m") c.compile.threshold.threshold_m = *v;
      if (a == "--threshold-quantile") c.compile.threshold.quantile = *v;
      if (a == "--max-fingertip-error-mm") c.compile.quantise.max_fingertip_error_m = *v / 1000.0;
      if (a == "--content-version") c.compile.content_version = static_cast<std::uint64_t>(*v);
      if ((a == "--window" && *v < 1) || (a == "--threshold-quantile" && (*v < 0 || *v > 1)) ||
          (a == "--max-fingertip-error-mm" && *v <= 0))
        return make_error("mgc: " + a + ": value out of range");
    } else if (!a.empty() && a[0] == '-') {
      return make_error("mgc: unknown option " + a);
    } else if (c.dataset.empty()) {
      c.dataset = a;
    } else {
      return make_error("mgc: unexpected argument " + a);
    }
  }
  if (c.dataset.empty() || c.output.empty())
    return make_error(std::string("mgc: a dataset and -o are required\n") + kUsage);
  c.compile.metadata_note = c.dataset;
  return c;
}

}  // namespace kiosk::mgc
