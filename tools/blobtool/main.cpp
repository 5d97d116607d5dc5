// blobtool: what an operator or content author runs to look inside a blob.
//
//   blobtool info FILE [--json [OUT]]   kind, versions, sections (tag, offset, size, count, hash ok)
//   blobtool verify FILE          exit 0 when intact and the runtime's own reader for its kind
//                                 (MotionDatabase, MapView) accepts it; otherwise one line naming
//                                 the file, the section and the problem, and exit 1
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "blob/reader.hpp"
#include "core/file_io.hpp"
#include "map/map_view.hpp"
#include "motion/motion_database.hpp"

namespace {

using kiosk::Status;
using kiosk::blob::BlobReport;
using kiosk::blob::fourcc_text;

std::string hex(const std::uint8_t* bytes, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += digits[bytes[i] >> 4];
    s += digits[bytes[i] & 15];
  }
  return s;
}

nlohmann::json report_json(const std::string& path, const BlobReport& r) {
  nlohmann::json j;
  j["file"] = path;
  j["intact"] = r.problems.empty();
  j["problems"] = r.problems;
  if (!r.header_ok) return j;
  j["kind"] = fourcc_text(r.header.kind);
  j["format_version"] = std::to_string(r.header.format_major) + "." + std::to_string(r.header.format_minor);
  j["content_version"] = r.header.content_version;
  j["build_id"] = hex(r.header.build_id, 16);
  j["total_size"] = r.header.total_size;
  j["sections"] = nlohmann::json::array();
  for (const auto& s : r.sections)
    j["sections"].push_back({{"tag", fourcc_text(s.entry.tag)},
                             {"offset", s.entry.offset},
                             {"size", s.entry.size},
                             {"count", s.entry.element_count},
                             {"in_bounds", s.in_bounds},
                             {"hash_ok", s.hash_ok}});
  return j;
}

void print_text(const std::string& path, const BlobReport& r) {
  std::printf("%s\n", path.c_str());
  if (r.header_ok) {
    std::printf("  kind %s, format %u.%u, content version %llu, %llu bytes, %u sections\n",
                fourcc_text(r.header.kind).c_str(), r.header.format_major, r.header.format_minor,
                static_cast<unsigned long long>(r.header.content_version),
                static_cast<unsigned long long>(r.header.total_size), r.header.section_count);
    std::printf("  build id %s\n", hex(r.header.build_id, 16).c_str());
    std::printf("  %-4s %10s %12s %10s  %s\n", "tag", "offset", "size", "count", "hash");
    for (const auto& s : r.sections)
      std::printf("  %-4s %10llu %12llu %10llu  %s\n", fourcc_text(s.entry.tag).c_str(),
                  static_cast<unsigned long long>(s.entry.offset), static_cast<unsigned long long>(s.entry.size),
                  static_cast<unsigned long long>(s.entry.element_count),
                  !s.in_bounds ? "out of bounds"
                  : s.hash_ok  ? "ok"
                               : "MISMATCH");
  }
  for (const auto& p : r.problems) std::printf("  problem: %s\n", p.c_str());
}

// What the runtime's reader for the blob's kind finds wrong inside the sections: the same
// validation the appliance runs when it opens the blob, so verify never passes what it refuses.
void check_contents(std::span<const std::byte> bytes, const std::string& path, BlobReport& report) {
  if (!report.problems.empty()) return;
  Status opened;
  if (report.header.kind == kiosk::motion::kMotionKind) {
    auto db = kiosk::motion::MotionDatabase::open(bytes, path);
    if (!db) opened = db.error();
  } else if (report.header.kind == kiosk::map::kMapKind) {
    auto map = kiosk::map::MapView::open(bytes, path);
    if (!map) opened = map.error();
  } else {
    opened = kiosk::make_error(path + ": header: kind '" + fourcc_text(report.header.kind) +
                               "' is none the runtime reads (MOTN, MAP )");
  }
  if (!opened) report.problems.push_back(opened.error().message);
}

}  // namespace

int main(int argc, char** argv) {
  std::string info_path, verify_path;
  std::optional<std::string> json;
  kiosk::cli::Parser cli("blobtool", "looks inside a blob (map.blob, motion.blob)");
  kiosk::cli::Parser& info = cli.command("info", "kind, versions, sections (tag, offset, size, count, hash ok)");
  info.positional("FILE", info_path, "the blob");
  info.optional_value("--json", json, "OUT", "the report as JSON, to OUT or stdout");
  kiosk::cli::Parser& verify =
      cli.command("verify", "exit 0 when intact and the runtime's reader for its kind accepts it");
  verify.positional("FILE", verify_path, "the blob");
  if (auto exit = cli.parse(argc, argv)) return *exit;
  const std::string path = cli.command() == "info" ? info_path : verify_path;
  if (json)
    if (Status s = kiosk::cli::check_output(*json); !s) return cli.fail(s.error().message);

  auto file = kiosk::MappedFile::open(path);
  if (!file) return cli.fail(file.error().message);
  BlobReport report = kiosk::blob::inspect(file->bytes(), path);
  check_contents(file->bytes(), path, report);
  if (cli.command() == "verify") {
    if (report.problems.empty()) return 0;
    return cli.fail(report.problems.front());
  }
  if (json) {
    const std::string text = report_json(path, report).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    if (Status s = kiosk::cli::write_output(*json, text); !s) return cli.fail(s.error().message);
  } else {
    print_text(path, report);
  }
  return report.problems.empty() ? 0 : 1;
}
