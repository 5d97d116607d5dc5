// Inside the appliance: what boot makes and the loop uses, in three parts — the Board (the HAL
// handles), the Guide (behaviour over the content) and the report — plus the workers that feed
// the tick and the loop's own machinery. Private to firmware/.
#pragma once

#include <memory>
#include <thread>

#include "firmware/appliance.hpp"
#include "firmware/board/board.hpp"
#include "firmware/guide/button_panel.hpp"
#include "firmware/guide/guide.hpp"
#include "firmware/guide/lamps.hpp"
#include "firmware/loop/stage_timer.hpp"
#include "firmware/loop/tick_loop.hpp"
#include "firmware/report/frame_recorder.hpp"
#include "firmware/report/report_recorder.hpp"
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
    if (visitor) visitor->stop();
    if (poster_loader.joinable()) poster_loader.join();
    speech.stop();
  }

  ApplianceOptions options;
  std::int64_t process_start_ns = 0;
  std::int64_t duration_ns = 0;  // 0: forever
  std::int64_t start_ns = 0;     // the loop's first tick (clock time)

  Board board;
  std::unique_ptr<ApplianceUpdates> updates;  // with --update-data: the slots and the agent
  Content content;
  RunReport report;
  ReportRecorder recorder;  // the Guide's observer, into `report`
  std::unique_ptr<ButtonPanel> buttons;
  std::unique_ptr<Lamps> lamps;  // drives board.outputs when the board has lamps
  std::unique_ptr<Guide> guide;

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
