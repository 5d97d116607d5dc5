// Parsing mgc's arguments.
#include "mgc/options.hpp"

#include "core/number_text.hpp"

namespace kiosk::mgc {

namespace {

Error flag_error(const Error& e) { return make_error("mgc: " + e.message); }

// The numeric options, each parsed strictly with its range (a wrapped, negative or partly read
// number used to be taken: --content-version -1 became 2^64-1, which no later content can top).
Status numeric_option(const std::string& flag, const std::string& text, CompileOptions& o) {
  Status s;
  auto positive = [&](double& out, double scale) -> Status {
    auto v = parse_real(flag, text, 0.0);
    if (!v) return v.error();
    if (!(*v > 0)) return make_error(flag + ": '" + text + "' must be above 0");
    out = *v * scale;
    return {};
  };
  if (flag == "--threads") s = parse_into(flag, text, o.distance.threads, 0, 1024);
  else if (flag == "--window") s = parse_into(flag, text, o.distance.window_frames, 1, 300);
  else if (flag == "--min-jump") s = parse_into(flag, text, o.distance.min_jump_frames, 0);
  else if (flag == "--threshold-m") s = parse_into(flag, text, o.threshold.threshold_m, 0.0, 10.0);
  else if (flag == "--threshold-quantile") s = parse_into(flag, text, o.threshold.quantile, 0.0, 1.0);
  else if (flag == "--max-fingertip-error-mm") s = positive(o.quantise.max_fingertip_error_m, 1.0 / 1000.0);
  else if (flag == "--content-version") {
    auto v = parse_unsigned(flag, text);
    if (!v) return v.error();
    o.content_version = *v;
  }
  return s;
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
      auto w = parse_real(a, v->substr(eq + 1), 0.0, 1000.0);
      if (!w) return flag_error(w.error());
      c.compile.joint_weights[v->substr(0, eq)] = *w;
    } else if (a == "--threads" || a == "--window" || a == "--min-jump" || a == "--threshold-m" ||
               a == "--threshold-quantile" || a == "--max-fingertip-error-mm" || a == "--content-version") {
      auto v = value();
      if (!v) return v.error();
      if (Status s = numeric_option(a, *v, c.compile); !s) return flag_error(s.error());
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
