// The run report as JSON (written after the loop; never during it).
#include <nlohmann/json.hpp>

#include <algorithm>

#include "firmware/report/report_json.hpp"
#include "core/file_io.hpp"
#include "firmware/service/content_versions.hpp"

namespace kiosk::firmware {
namespace {

nlohmann::json stages_json(const RunReport& r) {
  nlohmann::json stages = nlohmann::json::object();
  for (std::size_t i = 0; i < kStageCount; ++i) {
    const StageSummary& s = r.stages[i];
    stages[std::string(stage_name(static_cast<Stage>(i)))] = {
        {"p50_us", s.p50_us},       {"p99_us", s.p99_us},           {"max_us", s.max_us},
        {"budget_us", s.budget_us}, {"over_budget", s.over_budget}, {"samples", s.samples}};
  }
  return stages;
}

// A destination's id on the content running at the end; a visit from before a content swap may
// name an index that map does not have.
std::string destination_id(const map::MapView& map, int d) {
  if (d < 0 || static_cast<std::size_t>(d) >= map.destinations().size()) return "#" + std::to_string(d);
  return std::string(map.text(map.destinations()[static_cast<std::size_t>(d)].id));
}

// The blobs running at the end: content version and build id each.
nlohmann::json content_json(const Content& content) {
  auto blob = [](const blob::BlobHeader& h) {
    const BlobIdentity id = blob_identity(h);
    return nlohmann::json{{"content_version", id.content_version}, {"build_id", id.build_id}};
  };
  return {{"motion", blob(content.motion.blob_header())}, {"map", blob(content.map.view().header())}};
}

}  // namespace

std::string report_json_text(const RunReport& r, const Content& content) {
  const map::MapView& map = content.map.view();
  nlohmann::json j;
  j["board"] = r.board;
  j["device"] = r.device;
  j["content"] = content_json(content);
  j["log_events_dropped"] = r.log_events_dropped;
  j["first_frame_ms"] = r.first_frame_ms;
  j["boot_ms"] = nlohmann::json::object();
  for (const auto& [phase, ms] : r.boot_ms) j["boot_ms"][phase] = ms;
  j["ticks"] = r.ticks;
  j["overruns"] = r.overruns;
  j["skipped_periods"] = r.skipped_periods;
  j["heap_allocations_in_ticks"] = r.heap_allocations_in_ticks;
  j["states"] = nlohmann::json::array();
  for (const StateEntry& e : r.states)
    j["states"].push_back({{"tick", e.tick}, {"state", std::string(state_name(e.state))}});
  j["stages"] = stages_json(r);
  j["visits"] = nlohmann::json::array();
  for (const Visit& v : r.visits) {
    nlohmann::json legs = nlohmann::json::array();
    for (int i = 0; i < std::min(v.legs_total, kMaxLegsReported); ++i) {
      const LegTrace& t = v.legs[static_cast<std::size_t>(i)];
      legs.push_back({{"trace_ticks", t.trace_ticks},
                      {"fingertip_mean_mm", t.mean_mm()},
                      {"fingertip_max_mm", t.distance_max_mm}});
    }
    j["visits"].push_back({{"destination", destination_id(map, v.destination)},
                           {"legs_total", v.legs_total},
                           {"legs_explained", v.legs_explained},
                           {"completed", v.completed},
                           {"start_tick", v.start_tick},
                           {"legs", legs}});
  }
  const ViewStats& view = r.view;
  j["view"] = {{"route_occluded_share",
                {{"mean", view.trace_ticks ? view.occluded_sum / static_cast<double>(view.trace_ticks) : 0.0},
                 {"median", view.occluded_quantile(0.5)},
                 {"p95", view.occluded_quantile(0.95)},
                 {"ticks", view.trace_ticks}}},
               {"facing_visitor_share", ViewStats::share(view.facing_ticks, view.talk_ticks)},
               {"talk_ticks", view.talk_ticks},
               {"body_on_board_share", ViewStats::share(view.on_board_ticks, view.explain_ticks)}};
  j["tracking"] = {{"frames", r.tracking_frames}, {"max_us", r.tracking_max_us}};
  j["depth_sensor"] = {{"outages", r.depth_outages.count},
                       {"outage_s", r.depth_outages.total_s},
                       {"last_error", r.depth_outages.last_error},
                       {"connected", r.depth_outages.connected}};
  nlohmann::json lamps = nlohmann::json::array();
  for (const LampEntry& l : r.lamps)
    lamps.push_back({{"name", l.name}, {"switched_on", l.switched_on}, {"on_s", l.on_s}});
  j["lamps"] = lamps;
  if (r.tracking_truth.samples > 0)
    j["tracking"]["truth"] = {{"samples", r.tracking_truth.samples},
                              {"error_mean_cm", r.tracking_truth.error_sum_cm / r.tracking_truth.samples},
                              {"error_max_cm", r.tracking_truth.error_max_cm}};
  j["watchdog_pings"] = r.watchdog_pings;
  const DisplayReport& d = r.display;
  j["display"] = {{"frames_presented", d.frames_presented},
                  {"frames_shown", d.frames_shown},
                  {"flips_missed", d.flips_missed},
                  {"frames_dropped_outage", d.frames_dropped_outage},
                  {"outages", d.outages},
                  {"outage_s", d.outage_s},
                  {"first_shown_ms", d.first_shown_ms}};
  j["voice"] = {{"ready", r.voice_ready}, {"sentences_spoken", r.sentences_spoken}};
  nlohmann::json heard = nlohmann::json::array();
  for (const auto& e : r.speech_events)
    heard.push_back({{"tick", e.tick},
                     {"destination", e.destination >= 0 ? nlohmann::json(destination_id(map, e.destination))
                                                        : nlohmann::json(nullptr)},
                     {"confidence", e.confidence}});
  j["speech"] = {{"ready", r.speech_ready}, {"error", r.speech_error}, {"heard", heard}};
  nlohmann::json swaps = nlohmann::json::array();
  for (const ContentSwapEntry& e : r.content_swaps)
    swaps.push_back({{"tick", e.tick},
                     {"version", e.version},
                     {"slot", e.slot},
                     {"after_attract_s", e.after_attract_s},
                     {"ready_to_swap_s", e.ready_to_swap_s},
                     {"build_s", e.build_s},
                     {"health", e.health}});
  j["content_swaps"] = swaps;
  if (!r.content_update_json.empty())
    j["content_update"] = nlohmann::json::parse(r.content_update_json, nullptr, false);
  j["wall_s"] = r.wall_s;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Status write_report_json(const RunReport& r, const std::filesystem::path& file, const Content& content) {
  return write_file_atomic(file.string(), report_json_text(r, content));
}

}  // namespace kiosk::firmware
