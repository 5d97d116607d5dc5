#include "audio/resampler.hpp"

#include <speex/speex_resampler.h>

#include <string>

namespace kiosk::audio {

struct Resampler::Handles {
  SpeexResamplerState* st = nullptr;
  ~Handles() {
    if (st) speex_resampler_destroy(st);
  }
};

Resampler::~Resampler() = default;

Result<std::unique_ptr<Resampler>> Resampler::create(int in_rate_hz, int out_rate_hz, int quality) {
  if (in_rate_hz < 1000 || in_rate_hz > 192000 || out_rate_hz < 1000 || out_rate_hz > 192000)
    return make_error("resampler: rates " + std::to_string(in_rate_hz) + " -> " + std::to_string(out_rate_hz) +
                      " Hz outside 1000..192000");
  if (quality < 0 || quality > 10) return make_error("resampler: quality " + std::to_string(quality) + " not 0..10");
  std::unique_ptr<Resampler> r(new Resampler);
  r->h_ = std::make_unique<Handles>();
  int err = 0;
  r->h_->st = speex_resampler_init(1, spx_uint32_t(in_rate_hz), spx_uint32_t(out_rate_hz), quality, &err);
  if (!r->h_->st) return make_error(std::string("resampler: ") + speex_resampler_strerror(err));
  speex_resampler_skip_zeros(r->h_->st);  // no leading delay: sample 0 in is sample 0 out
  r->in_rate_ = in_rate_hz;
  r->out_rate_ = out_rate_hz;
  return r;
}

void Resampler::process(std::span<const std::int16_t> in, std::vector<std::int16_t>& out) {
  const std::size_t room = in.size() * std::size_t(out_rate_) / std::size_t(in_rate_) + 64;
  const std::size_t at = out.size();
  out.resize(at + room);
  spx_uint32_t in_len = spx_uint32_t(in.size()), out_len = spx_uint32_t(room);
  speex_resampler_process_int(h_->st, 0, in.data(), &in_len, out.data() + at, &out_len);
  out.resize(at + out_len);
}

void Resampler::flush(std::vector<std::int16_t>& out) {
  const std::vector<std::int16_t> zeros(std::size_t(speex_resampler_get_input_latency(h_->st)), 0);
  process(zeros, out);
}

Result<std::vector<std::int16_t>> resample(std::span<const std::int16_t> in, int in_rate_hz, int out_rate_hz) {
  if (in_rate_hz == out_rate_hz) return std::vector<std::int16_t>(in.begin(), in.end());
  auto r = Resampler::create(in_rate_hz, out_rate_hz);
  if (!r) return r.error();
  std::vector<std::int16_t> out;
  out.reserve(in.size() * std::size_t(out_rate_hz) / std::size_t(in_rate_hz) + 64);
  (*r)->process(in, out);
  (*r)->flush(out);
  return out;
}

}  // namespace kiosk::audio
