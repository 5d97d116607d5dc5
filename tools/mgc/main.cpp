// mgc: the motion-graph compiler. dataset.toml -> motion.blob (+ report JSON). See README.md.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/file_io.hpp"
#include "mgc/compile.hpp"
#include "mgc/dataset_import.hpp"
#include "mgc/options.hpp"

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  auto cl = kiosk::mgc::parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
  if (!cl) {
    std::fprintf(stderr, "%s\n", cl.error().message.c_str());
    return 2;
  }
  // Both outputs are checked before the work and replaced together after it: a failed run
  // (a bad --report folder included) leaves the old blob and report as they were.
  for (const std::string* path : {&cl->output, &cl->report})
    if (kiosk::Status s = path->empty() ? kiosk::Status{} : kiosk::check_output_path(*path); !s) {
      std::fprintf(stderr, "mgc: %s\n", s.error().message.c_str());
      return 1;
    }
  auto set = kiosk::mgc::import_dataset_file(cl->dataset);
  if (!set) {
    std::fprintf(stderr, "mgc: %s\n", set.error().message.c_str());
    return 1;
  }
  auto compiled = kiosk::mgc::compile(*set, cl->compile);
  if (!compiled) {
    std::fprintf(stderr, "mgc: %s: %s\n", cl->dataset.c_str(), compiled.error().message.c_str());
    return 1;
  }
  nlohmann::json& report = compiled->report;
  report["build_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report["output"] = cl->output;
  kiosk::StagedOutputs outputs;
  kiosk::Status staged = outputs.stage(cl->output, compiled->blob);
  if (staged && !cl->report.empty())
    staged = outputs.stage(cl->report, report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  if (staged) staged = outputs.commit();
  if (!staged) {
    std::fprintf(stderr, "mgc: %s\n", staged.error().message.c_str());
    return 1;
  }
  std::printf("%s: %u frames, %zu bytes (%.1f %% of raw float), %.2f s\n", cl->output.c_str(), set->frame_count(),
              compiled->blob.size(), 100.0 * report["blob_to_raw_ratio"].get<double>(),
              report["build_seconds"].get<double>());
  return 0;
}
