// The run report as JSON, written after the loop (never during it), atomically.
#pragma once

#include <filesystem>
#include <string>

#include "core/result.hpp"
#include "firmware/guide/content.hpp"
#include "firmware/report/run_report.hpp"

namespace kiosk::firmware {

Status write_report_json(const RunReport& report, const std::filesystem::path& file, const Content& content);
// The same text (guide-appliance --json without a file prints it on stdout).
std::string report_json_text(const RunReport& report, const Content& content);

}  // namespace kiosk::firmware
