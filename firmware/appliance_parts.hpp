// Inside the appliance: what boot makes and the loop uses, in three parts — the Board (the HAL
// handles), the Guide (behaviour over the content) and the report — plus the workers that feed
// the tick and the loop's own machinery. Private to firmware/.
#pragma once

#include <memory>
#include <thread>

#include "firmware/appliance.hpp"
#include "firmware/board/board.hpp"
#include "firmware/calibration/calibration_file.hpp"
#include "firmware/guide/button_panel.hpp"
#include "firmware/guide/guide.hpp"
#include "firmware/guide/guide_build.hpp"
#include "firmware/guide/lamps.hpp"
#include "firmware/loop/stage_timer.hpp"
#include "firmware/loop/tick_loop.hpp"
#include "firmware/report/frame_recorder.hpp"
#include "firmware/report/report_recorder.hpp"
#include "firmware/service/event_logger.hpp"
#include "firmware/service/log_observer.hpp"
#include "firmware/service/service_status.hpp"
#include "firmware/workers/speech_service.hpp"
#include "firmware/workers/visitor_feed.hpp"
#include "render/image_io/png_image.hpp"
#include "render/renderer.hpp"

namespace kiosk::firmware {

struct ApplianceParts {
  ApplianceParts() : recorder(report) {}
  ApplianceParts(const ApplianceParts&) = delete;
  ApplianceParts& operator=(const ApplianceParts&) = delete;
  // Also on a failed boot: the workers are joined before anything they use goes.
  ~ApplianceParts() {
    updates.reset();  // the agent and the loader joined first: they build on the board and the recorder
    if (visitor) visitor->stop();
    if (poster_loader.joinable()) poster_loader.join();
    speech.stop();
    if (logger) logger->stop();  // what was posted is written
  }

  ApplianceOptions options;
  std::int64_t process_start_ns = 0;
  std::int64_t duration_ns = 0;  // 0: forever
  std::int64_t start_ns = 0;     // the loop's first tick (clock time)

  Board board;
  std::unique_ptr<ApplianceUpdates> updates;  // with --update-data: the slots and the agent
  RunReport report;
  ReportRecorder recorder;  // the Guide's events into `report`
  // The event log (service/): its thread, the Guide's events as log lines, and the one observer
  // the Guide is given: the report's recorder and the log together.
  std::unique_ptr<EventLogger> logger;
  std::unique_ptr<LogObserver> log_observer;
  std::unique_ptr<ObserverTee> observer;
  std::unique_ptr<ServiceStatus> status;  // STATUS=, from the notifier's opening on
  // The Guide owns the content and what derives from it (button panel, lamps); a hot swap
  // replaces it in one place (TickRunner::swap_content). Until make_runtime, the booted content.
  std::unique_ptr<Content> boot_content;
  std::unique_ptr<Guide> guide;
  RendererFit renderer_fit;  // what the renderer was made for: content must fit it to swap in
  // The saved on-site projector calibration (firmware/calibration/); none: the default framing.
  std::optional<CalibrationRecord> calibration;
  // A hot swap's content, taken from the loader between ticks and held until its strings are in
  // the renderer's glyph atlas and the guide is at attract.
  std::unique_ptr<GuideBuild> incoming;
  std::size_t incoming_prepared = 0;  // incoming->strings given to prepare_text so far
  std::int64_t incoming_ready_ns = 0;
  std::unique_ptr<render::Image> poster_next;  // the swapped content's, uploaded after the tick

  std::unique_ptr<VisitorFeed> visitor;
  SpeechService speech;

  std::unique_ptr<render::Renderer> renderer;
  std::thread poster_loader;
  std::unique_ptr<render::Image> poster;
  bool poster_uploaded = false;

  std::unique_ptr<StageTimer> timer;
  std::unique_ptr<TickLoop> loop;
  std::unique_ptr<FrameRecorder> frames;
};

}  // namespace kiosk::firmware
