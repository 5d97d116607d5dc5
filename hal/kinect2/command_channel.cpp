#include "hal/kinect2/command_channel.hpp"

#include <algorithm>

#include "hal/kinect2/bytes.hpp"

namespace kiosk::hal::kinect2 {

CommandChannel::CommandChannel(BulkPipe& pipe, std::string device)
    : pipe_(&pipe), device_(std::move(device)), response_(kLargePageBytes) {}

Result<std::span<const std::uint8_t>> CommandChannel::run(Command command, std::uint32_t max_response_bytes,
                                                          std::uint32_t min_response_bytes,
                                                          std::span<const std::uint32_t> params) {
  const std::string what = device_ + ": " + command_name(command, params);
  if (gone_) return make_error(what + ": sensor gone");
  if (max_response_bytes > response_.size()) return make_error(what + ": response larger than the largest page");
  Attempt a = attempt(command, max_response_bytes, min_response_bytes, params, what);
  if (!a.status.ok() && a.retryable) {
    ++retries_;
    Attempt second = attempt(command, max_response_bytes, min_response_bytes, params, what);
    if (!second.status.ok())
      return make_error(second.status.error().message +
                        " (after one retry; first try: " + a.status.error().message.substr(what.size() + 2) + ")");
    a = second;
  }
  if (!a.status.ok()) return a.status.error();
  return std::span<const std::uint8_t>(response_.data(), a.payload_bytes);
}

Status CommandChannel::run_simple(Command command, std::span<const std::uint32_t> params) {
  auto r = run(command, 0, 0, params);
  if (!r) return r.error();
  return {};
}

CommandChannel::Attempt CommandChannel::transfer_failure(const TransferResult& r, const std::string& what,
                                                         const char* phase) {
  Attempt a;
  switch (r.status) {
    case TransferStatus::kTimeout:
      a.status = make_error(what + ": no " + phase + " within " + std::to_string(kCommandTimeoutMs) + " ms");
      a.retryable = true;
      break;
    case TransferStatus::kNoDevice:
      gone_ = true;
      a.status = make_error(what + ": sensor gone during the " + phase);
      break;
    default:
      a.status = make_error(what + ": " + phase + " failed (" + r.detail + ")");
      a.retryable = true;
      break;
  }
  return a;
}

CommandChannel::Attempt CommandChannel::attempt(Command command, std::uint32_t max_response_bytes,
                                                std::uint32_t min_response_bytes, std::span<const std::uint32_t> params,
                                                const std::string& what) {
  const std::uint32_t sequence = sequence_++;
  const RequestPacket request = encode_request(sequence, command, max_response_bytes, params);
  const TransferResult w = pipe_->write(request.view(), kCommandTimeoutMs);
  if (w.status != TransferStatus::kOk) return transfer_failure(w, what, "request");
  if (w.bytes != request.size) {
    Attempt a;
    a.status = make_error(what + ": request sent " + std::to_string(w.bytes) + " of " + std::to_string(request.size) +
                          " bytes");
    a.retryable = true;
    return a;
  }
  Attempt payload;
  if (max_response_bytes > 0) {
    payload = read_payload(max_response_bytes, min_response_bytes, sequence, what);
    if (!payload.status.ok()) return payload;
  }
  Attempt done = read_completion(sequence, what);
  done.payload_bytes = payload.payload_bytes;
  return done;
}

CommandChannel::Attempt CommandChannel::read_payload(std::uint32_t max_response_bytes, std::uint32_t min_response_bytes,
                                                     std::uint32_t sequence, const std::string& what) {
  // A completion of an earlier (timed-out) request may still be queued: skip it, once.
  for (int tries = 0; tries < 2; ++tries) {
    // At least 16 bytes, so that a completion where the payload belongs is seen whole.
    const std::size_t room = std::max<std::size_t>(max_response_bytes, kCompletionBytes);
    const TransferResult r = pipe_->read({response_.data(), room}, kCommandTimeoutMs);
    if (r.status != TransferStatus::kOk) return transfer_failure(r, what, "response");
    std::span<const std::uint8_t> got(response_.data(), r.bytes);
    if (is_completion(got)) {
      if (load_u32(got, 4) != sequence && tries == 0) continue;
      Attempt a;
      a.status = make_error(what + ": premature completion instead of the response");
      a.retryable = true;
      return a;
    }
    if (r.bytes > max_response_bytes) {
      Attempt a;
      a.status = make_error(what + ": response of " + std::to_string(r.bytes) + " bytes (asked for " +
                            std::to_string(max_response_bytes) + ")");
      a.retryable = true;
      return a;
    }
    if (r.bytes < min_response_bytes) {
      Attempt a;
      a.status = make_error(what + ": response of " + std::to_string(r.bytes) + " bytes (want at least " +
                            std::to_string(min_response_bytes) + ")");
      a.retryable = true;
      return a;
    }
    Attempt a;
    a.payload_bytes = r.bytes;
    return a;
  }
  Attempt a;
  a.status = make_error(what + ": only stale completions instead of the response");
  a.retryable = true;
  return a;
}

CommandChannel::Attempt CommandChannel::read_completion(std::uint32_t sequence, const std::string& what) {
  for (int tries = 0; tries < 2; ++tries) {
    const TransferResult r = pipe_->read(completion_, kCommandTimeoutMs);
    if (r.status != TransferStatus::kOk) return transfer_failure(r, what, "completion");
    std::span<const std::uint8_t> got(completion_.data(), r.bytes);
    if (is_completion(got) && load_u32(got, 4) < sequence && tries == 0) continue;  // stale
    Attempt a;
    a.status = check_completion(got, sequence, what);
    a.retryable = !a.status.ok();
    return a;
  }
  Attempt a;
  a.status = make_error(what + ": only stale completions");
  a.retryable = true;
  return a;
}

}  // namespace kiosk::hal::kinect2
