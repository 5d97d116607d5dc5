// mgc's arguments on the shared parser.
#include "mgc/options.hpp"

#include "core/number_text.hpp"

namespace kiosk::mgc {

void declare_options(cli::Parser& cli, CommandLine& c) {
  CompileOptions& o = c.compile;
  cli.positional("DATASET.toml", c.dataset, "the capture set (tools/dataset/README.md)");
  cli.option("-o,--out", c.output, "motion.blob", "the motion blob to write").required();
  cli.alias("--output", "--out");
  cli.optional_value("--json", c.report, "FILE", "the compile report as JSON, to FILE or stdout");
  cli.alias("--report", "--json");
  cli.option("--threads", o.distance.threads, "N", "distance threads (0: one per core)", 0, 1024);
  cli.option("--window", o.distance.window_frames, "K", "frames compared around a transition", 1, 300);
  cli.option("--min-jump", o.distance.min_jump_frames, "FRAMES", "shortest jump kept", 0);
  cli.option("--threshold-m", o.threshold.threshold_m, "METRES", "transition threshold", 0.0, 10.0);
  cli.option("--threshold-quantile", o.threshold.quantile, "Q", "transition threshold as a quantile", 0.0, 1.0);
  cli.flag("--align-2d", o.distance.align_2d, "align the windows in the floor plane only");
  cli.repeated("--joint-weight", "NAME=W", "a joint's weight in the distance (0 excludes)",
               [&o](const std::string& v) -> Status {
                 const auto eq = v.find('=');
                 if (eq == std::string::npos) return make_error("--joint-weight: expected NAME=W, got \"" + v + "\"");
                 auto w = parse_real("--joint-weight", v.substr(eq + 1), 0.0, 1000.0);
                 if (!w) return w.error();
                 o.joint_weights[v.substr(0, eq)] = *w;
                 return {};
               });
  cli.option("--max-fingertip-error-mm", "MM", "quantisation error bound at the fingertip",
             [&o](const std::string& v) -> Status {
               auto mm = parse_real("--max-fingertip-error-mm", v, 0.0);
               if (!mm) return mm.error();
               if (!(*mm > 0)) return make_error("--max-fingertip-error-mm: '" + v + "' must be above 0");
               o.quantise.max_fingertip_error_m = *mm / 1000.0;
               return {};
             });
  cli.option("--content-version", o.content_version, "V", "the blob's content version (anti-downgrade)",
             std::uint64_t{0});
  cli.note("Both outputs are checked before the work and replaced together after it.");
}

}  // namespace kiosk::mgc
