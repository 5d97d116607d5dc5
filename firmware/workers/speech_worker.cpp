#include "firmware/workers/speech_worker.hpp"

#include <algorithm>
#include <cstring>

namespace kiosk::firmware {

namespace {

constexpr std::int64_t kRetryNs = 500'000'000;

void copy_text(char (&dst)[96], const std::string& src) {
  const std::size_t n = std::min(src.size(), sizeof(dst) - 1);
  std::memcpy(dst, src.data(), n);
  dst[n] = '\0';
}

}  // namespace

SpeechEvent to_event(const RecognitionResult& r) {
  SpeechEvent e;
  e.kind = SpeechEvent::Kind::rejected;
  for (const speech::Candidate& c : r.candidates.view()) e.candidates[e.candidate_count++] = c.destination;
  e.answer = r.answer;
  e.pick = r.pick;
  if (e.candidate_count > 0) {
    e.kind = SpeechEvent::Kind::heard;
    e.destination = e.candidates[0];
  } else if (r.answer != speech::AnswerKind::none) {
    e.kind = SpeechEvent::Kind::answered;
  }
  e.confidence = r.confidence;
  e.playback_share = r.playback_share;
  e.speech_start_ns = r.speech_start_ns;
  e.decided_ns = r.decided_ns;
  copy_text(e.text, r.text);
  return e;
}

SpeechWorker::SpeechWorker(std::unique_ptr<Recognizer> recognizer, hal::AudioSource& source, const hal::Clock& clock,
                           SpeechWorkerConfig config)
    : recognizer_(std::move(recognizer)),
      source_(source),
      clock_(clock),
      config_(config),
      buffer_(config.read_samples) {}

SpeechWorker::~SpeechWorker() {
  stop();
  delete next_recognizer_.exchange(nullptr);
}

Status SpeechWorker::start() {
  if (thread_.joinable()) return make_error("speech worker: already started");
  if (!recognizer_) return make_error("speech worker: no recognizer");
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
  return {};
}

void SpeechWorker::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

bool SpeechWorker::wants_listening(std::int64_t now_ns) const {
  if (push_to_talk_.load(std::memory_order_relaxed)) return true;
  if (now_ns < window_until_ns_.load(std::memory_order_relaxed)) return true;
  return always_listening_.load(std::memory_order_relaxed) && presence_.load(std::memory_order_relaxed);
}

void SpeechWorker::publish(const SpeechEvent& e) {
  if (!events_.push(e)) dropped_.fetch_add(1, std::memory_order_relaxed);
}

void SpeechWorker::handle(const RecognitionResult& r) {
  SpeechEvent e = to_event(r);
  e.screen = utterance_screen_;
  publish(e);
}

void SpeechWorker::run() {
  bool was_speech = false;
  while (!stop_.load(std::memory_order_relaxed)) {
    if (Recognizer* next = next_recognizer_.exchange(nullptr, std::memory_order_acq_rel)) {
      recognizer_.reset(next);  // the old content's grammar goes, on this thread
      listening_.store(false, std::memory_order_relaxed);
      was_speech = false;
    }
    const std::int64_t now = clock_.now_ns();
    std::int64_t first_ns = now;
    auto n = source_.read(now, now + config_.read_timeout_ns, buffer_, &first_ns);
    if (!n) {
      SpeechEvent e;
      e.kind = SpeechEvent::Kind::audio_error;
      copy_text(e.text, n.error().message);
      publish(e);
      std::this_thread::sleep_for(std::chrono::nanoseconds(kRetryNs));
      continue;
    }
    if (*n == 0) {  // a source with nothing yet that returned early
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    const bool listen = wants_listening(now);
    if (!listen) {
      if (listening_.exchange(false, std::memory_order_relaxed)) {
        if (auto r = recognizer_->finish()) handle(*r);
        was_speech = false;
      }
      continue;
    }
    listening_.store(true, std::memory_order_relaxed);
    recognizer_->listen_for(answer_.load(std::memory_order_relaxed) ? speech::Listening::answer
                                                                    : speech::Listening::request);
    results_.clear();
    if (!recognizer_->in_speech()) utterance_screen_ = screen_.load(std::memory_order_relaxed);
    recognizer_->feed(std::span<const std::int16_t>(buffer_.data(), *n), first_ns, results_);
    for (const RecognitionResult& r : results_) handle(r);
    if (recognizer_->in_speech() && !was_speech) {
      SpeechEvent e;
      e.kind = SpeechEvent::Kind::speech_started;
      e.speech_start_ns = first_ns;
      publish(e);
    }
    was_speech = recognizer_->in_speech();
  }
}

}  // namespace kiosk::firmware
