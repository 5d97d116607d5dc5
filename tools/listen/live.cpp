#include "live.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "hal/audio_alsa/audio_alsa.hpp"
#include "hal/clock/monotonic_clock.hpp"

namespace kiosk::listen {

namespace {

std::atomic<bool> g_stop{false};

void on_signal(int) { g_stop.store(true); }

void print_heard(const speech::RecognitionResult& r, std::span<const speech::DestinationSpeech> dests, bool json) {
  const char* id = r.destination < 0 ? nullptr : dests[std::size_t(r.destination)].id.c_str();
  if (json) {
    nlohmann::ordered_json j;
    j["destination"] = id ? nlohmann::ordered_json(id) : nlohmann::ordered_json(nullptr);
    j["text"] = r.text;
    j["confidence"] = r.confidence;
    j["verdict"] = std::string(speech::verdict_name(r.verdict));
    std::printf("%s\n", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    std::printf("%s  (heard \"%s\", confidence %.3f, %s)\n", id ? id : "rejected", r.text.c_str(), double(r.confidence),
                std::string(speech::verdict_name(r.verdict)).c_str());
  }
  std::fflush(stdout);
}

}  // namespace

int listen_live(speech::Recognizer& recognizer, std::span<const speech::DestinationSpeech> destinations,
                const LiveOptions& o) {
  auto mic = hal::AlsaCapture::open({o.device, o.channels});
  if (!mic) return std::fprintf(stderr, "listen: %s\n", mic.error().message.c_str()), 1;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::fprintf(stderr, "listen: %s, %d channel(s) mixed down; speak a destination (Ctrl-C ends)\n", o.device.c_str(),
               (*mic)->info().channels);
  std::vector<std::int16_t> chunk(1600);  // 100 ms
  std::vector<speech::RecognitionResult> heard;
  const hal::MonotonicClock clock;  // the capture stamps its samples on CLOCK_MONOTONIC too
  const std::int64_t end =
      o.seconds > 0 ? clock.now_ns() + std::int64_t(o.seconds * 1e9) : std::numeric_limits<std::int64_t>::max();
  for (std::int64_t now = clock.now_ns(); !g_stop.load() && now < end; now = clock.now_ns()) {
    std::int64_t first_ns = 0;
    auto n = (*mic)->read(now, now + 100'000'000, chunk, &first_ns);
    if (!n) return std::fprintf(stderr, "listen: %s\n", n.error().message.c_str()), 1;
    heard.clear();
    recognizer.feed(std::span(chunk.data(), *n), first_ns, heard);
    for (const speech::RecognitionResult& r : heard) print_heard(r, destinations, o.json);
  }
  if (auto r = recognizer.finish()) print_heard(*r, destinations, o.json);
  return 0;
}

}  // namespace kiosk::listen
