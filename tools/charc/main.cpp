// charc: the character compiler. CHARACTER.glb / .gltf / .vrm -> character.blob (and a JSON
// report). See README.md.
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "charc/compile.hpp"
#include "charc/gltf_import.hpp"
#include "charc/report_json.hpp"
#include "core/file_io.hpp"

namespace {

using namespace kiosk;
using namespace kiosk::charc;

struct Args {
  std::string source, out;
  std::optional<std::string> report;
  ImportOptions import;
  CompileOptions compile;
};

int run(const Args& a, const cli::Parser& cli) {
  const auto start = std::chrono::steady_clock::now();
  const bool report_to_file = a.report && !cli::is_stdout(*a.report);
  if (Status s = check_output_path(a.out); !s) return cli.fail(s.error().message);
  if (a.report)
    if (Status s = cli::check_output(*a.report); !s) return cli.fail(s.error().message);
  auto bytes = read_file_bytes(a.source);
  if (!bytes) return cli.fail(bytes.error().message);
  std::string gltf_warnings;
  auto model = load_gltf_file(a.source, gltf_warnings);
  if (!model) return cli.fail(model.error().message);
  auto source = import_character(*model, a.source, a.import);
  if (!source) return cli.fail(source.error().message);
  if (!gltf_warnings.empty()) source->warnings.push_back(gltf_warnings);
  auto writer = compile_character(*source, *bytes, a.compile);
  if (!writer) return cli.fail(writer.error().message);
  auto blob = writer->finish();
  if (!blob) return cli.fail(blob.error().message);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string report = report_json(*source, blob->size(), seconds);
  StagedOutputs outputs;
  Status staged = outputs.stage(a.out, *blob);
  if (staged && report_to_file) staged = outputs.stage(*a.report, report);
  if (staged) staged = outputs.commit();
  if (!staged) return cli.fail(staged.error().message);
  if (a.report && !report_to_file)
    if (Status s = cli::write_output(*a.report, report); !s) return cli.fail(s.error().message);
  std::FILE* summary = a.report && !report_to_file ? stderr : stdout;
  std::fprintf(summary,
               "charc: %s: %zu joints, %zu triangles, %zu textures, %zu morphs, %.2f m tall -> %s (%zu bytes)\n",
               a.source.c_str(), source->joints.size(), source->indices.size() / 3, source->textures.size(),
               source->morphs.size(), static_cast<double>(source->standing_height_m), a.out.c_str(), blob->size());
  for (const auto& w : source->warnings) std::fprintf(stderr, "charc: %s: warning: %s\n", a.source.c_str(), w.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  cli::Parser cli("charc", "the character compiler: a skinned glTF / VRM character -> character.blob");
  cli.positional("CHARACTER", a.source, "a .glb, .vrm or .gltf with a skin");
  cli.option("-o,--out", a.out, "character.blob", "the character blob to write").required();
  cli.optional_value("--report", a.report, "R.json", "the compile report as JSON, to R.json or stdout");
  cli.alias("--json", "--report");
  cli.option("--bone-map", a.import.bone_map_path, "MAP.toml",
             "plain glTF: [bones] humanoid bone (VRM 1.0 name) = node name");
  cli.option("--max-texture", a.import.max_texture_px, "PX", "longest texture side kept (halved until it fits)", 16,
             8192);
  cli.option("--content-version", a.compile.content_version, "N", "the blob's content version", std::uint64_t{0});
  if (auto exit = cli.parse(argc, argv)) return *exit;
  return run(a, cli);
}
