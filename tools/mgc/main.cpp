// mgc: the motion-graph compiler. dataset.toml -> motion.blob (+ report JSON). See README.md.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/file_io.hpp"
#include "mgc/compile.hpp"
#include "mgc/dataset_import.hpp"
#include "cli/output.hpp"
#include "cli/progress.hpp"
#include "mgc/options.hpp"

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  kiosk::mgc::CommandLine cl;
  kiosk::cli::Parser cli("mgc", "the motion-graph compiler: dataset.toml -> motion.blob (+ report JSON)");
  kiosk::mgc::declare_options(cli, cl);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  cl.compile.metadata_note = cl.dataset;
  const bool report_to_file = cl.report && !kiosk::cli::is_stdout(*cl.report);
  // Both outputs are checked before the work and replaced together after it: a failed run
  // (a bad --json folder included) leaves the old blob and report as they were.
  if (kiosk::Status s = kiosk::check_output_path(cl.output); !s) return cli.fail(s.error().message);
  if (cl.report)
    if (kiosk::Status s = kiosk::cli::check_output(*cl.report); !s) return cli.fail(s.error().message);
  kiosk::cli::Progress progress("mgc");
  progress.step("reading " + cl.dataset);
  auto set = kiosk::mgc::import_dataset_file(cl.dataset);
  if (!set) return progress.finish(), cli.fail(set.error().message);
  cl.compile.on_step = [&progress](const std::string& step) { progress.step(step); };
  auto compiled = kiosk::mgc::compile(*set, cl.compile);
  progress.finish();
  if (!compiled) return cli.fail(cl.dataset + ": " + compiled.error().message);
  nlohmann::json& report = compiled->report;
  report["build_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report["output"] = cl.output;
  const std::string report_text = report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  kiosk::StagedOutputs outputs;
  kiosk::Status staged = outputs.stage(cl.output, compiled->blob);
  if (staged && report_to_file) staged = outputs.stage(*cl.report, report_text);
  if (staged) staged = outputs.commit();
  if (!staged) return cli.fail(staged.error().message);
  if (cl.report && !report_to_file)  // the report on stdout: the summary goes to stderr
    if (kiosk::Status s = kiosk::cli::write_output(*cl.report, report_text); !s) return cli.fail(s.error().message);
  std::fprintf(cl.report && !report_to_file ? stderr : stdout,
               "%s: %u frames, %zu bytes (%.1f %% of raw float), %.2f s\n", cl.output.c_str(), set->frame_count(),
               compiled->blob.size(), 100.0 * report["blob_to_raw_ratio"].get<double>(),
               report["build_seconds"].get<double>());
  return 0;
}
