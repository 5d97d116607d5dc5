// hal::AudioSource / hal::AudioSink: sound in and out of the box. In: 16 kHz signed 16-bit
// mono (a multichannel microphone array is mixed down by the backend). Out: the guide's voice,
// 16-bit mono at the sink's rate. ALSA backends on the box; in the sim, WAV files from the
// scenario in and a WAV file beside the video out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/result.hpp"

namespace kiosk::hal {

inline constexpr int kCaptureRateHz = 16000;

class AudioSource {
 public:
  virtual ~AudioSource() = default;
  // Fills `out` with the samples captured from the last call up to now_ns (a real device:
  // whatever is buffered; it blocks at most until deadline_ns for at least one sample).
  // Returns how many were written; the timestamp of the first one goes to *first_sample_ns.
  virtual Result<std::size_t> read(std::int64_t now_ns, std::int64_t deadline_ns, std::span<std::int16_t> out,
                                   std::int64_t* first_sample_ns) = 0;
};

class AudioSink {
 public:
  virtual ~AudioSink() = default;
  virtual int rate_hz() const = 0;
  // Queues samples to play from `start_ns` on (the sim writes them at that place in its WAV);
  // never blocks the caller for long.
  virtual Status play(std::int64_t start_ns, std::span<const std::int16_t> samples) = 0;
  // Stops what is playing (the visitor left mid-sentence).
  virtual void stop(std::int64_t now_ns) = 0;
};

}  // namespace kiosk::hal
