#include "firmware/guide/guide_build.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "speech/destination_speech.hpp"

namespace kiosk::firmware {

RendererFit RendererFit::of(const Content& content) {
  const map::BoardRecord& b = content.map.view().board();
  return {content.motion.skeleton(), b.width_m, b.height_m, b.lower_edge_m};
}

std::string needs_restart(const RendererFit& fit, const Content& next) {
  const Skeleton& b = next.motion.skeleton();
  if (fit.skeleton.names != b.names || fit.skeleton.parents != b.parents)
    return "its skeleton differs from the one the renderer was made for";
  const map::BoardRecord& rb = next.map.view().board();
  if (fit.board_width_m != rb.width_m || fit.board_height_m != rb.height_m || fit.board_lower_edge_m != rb.lower_edge_m)
    return "its board geometry differs from the one the renderer was made for";
  return {};
}

namespace {

// Until every sentence is ready, or synthesis failed as it would at boot (the guide then
// explains silently, as the running one does).
Status wait_for_voice(GuideVoice& voice, double timeout_s) {
  using clock = std::chrono::steady_clock;
  const auto until = clock::now() + std::chrono::duration<double>(timeout_s);
  while (!voice.settled()) {
    if (clock::now() > until) return make_error("the leg sentences were not synthesised in time");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {};
}

}  // namespace

Result<std::unique_ptr<GuideBuild>> build_guide(const std::filesystem::path& dir, const BoardConfig& board,
                                                GuideObserver& observer, const GuideBuildOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto content = load_content(dir);  // blobs mapped and validated, every destination planned
  if (!content) return content.error();
  if (options.renderer) {
    if (const std::string why = needs_restart(*options.renderer, *content); !why.empty()) {
      std::fprintf(stderr, "guide-appliance: content swap: %s: %s\n", dir.string().c_str(), why.c_str());
      return std::unique_ptr<GuideBuild>();
    }
  }
  auto build = std::make_unique<GuideBuild>();
  if (options.speech) {
    auto recognizer = speech::Recognizer::create({}, speech::destination_speech(content->map.view()));
    if (!recognizer) return recognizer.error();
    build->recognizer = std::move(*recognizer);
  }
  if (options.poster && !content->poster_png.empty()) {
    auto img = render::read_png_at_most(content->poster_png.string(), board.display_width_px);
    if (!img) return img.error();
    build->poster = std::make_unique<render::Image>(std::move(*img));
  }
  auto guide = Guide::create(std::make_unique<Content>(std::move(*content)), board, observer);
  if (!guide) return guide.error();
  build->guide = std::move(*guide);
  build->guide->voice().start_synthesis({});
  if (Status s = wait_for_voice(build->guide->voice(), options.voice_timeout_s); !s) return s.error();
  build->strings = build->guide->scene().strings();
  build->build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return build;
}

}  // namespace kiosk::firmware
