// Pulling a channel's bundle from any static HTTP(S) server or CDN with libcurl, nothing
// home-made on the server side:
//   - conditional GET: If-None-Match with the ETag of the last complete download (304: nothing new);
//   - resumed downloads: a partial file is kept with the ETag it belongs to, and the next try
//     asks for "Range: bytes=N-" with If-Range, so a changed bundle restarts from zero;
//   - exponential backoff with jitter after failures (next_delay_ms());
//   - TLS with the system CAs, or only a pinned CA file from the board.
// Files in work_dir: download.part (+ .etag), download.bundle (complete), download.etag.
#pragma once

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include "core/result.hpp"

namespace kiosk::update {

struct PullOptions {
  std::string url;                 // the channel: http(s)://host/path/content.bundle
  std::filesystem::path work_dir;  // on the data partition
  std::string pinned_ca_file;      // PEM; empty: the system's CAs
  long connect_timeout_ms = 10000;
  long stall_timeout_s = 30;  // abort when less than 1 byte/s arrives for this long
  std::uint32_t backoff_initial_ms = 1000;
  std::uint32_t backoff_max_ms = 5 * 60 * 1000;
};

enum class PullOutcome { not_modified, downloaded, failed };

struct PullResult {
  PullOutcome outcome = PullOutcome::failed;
  std::filesystem::path bundle;      // when downloaded
  std::uint64_t resumed_from = 0;    // bytes already on disk that this request continued from
  std::uint64_t bytes_received = 0;  // body bytes of this request
  long http_status = 0;
  std::string message;
};

class HttpPuller {
 public:
  explicit HttpPuller(PullOptions options);

  // One request (or none, when a complete download is still waiting to be installed).
  PullResult fetch();
  // After a failure: initial * 2^(failures-1), capped, ±25 % jitter; 0 after a success.
  std::uint32_t next_delay_ms();
  // The caller is done with download.bundle (installed or refused): it goes, its ETag stays, so
  // the same bundle is not fetched again.
  void forget_download();

  std::filesystem::path part_path() const { return options_.work_dir / "download.part"; }
  std::filesystem::path bundle_path() const { return options_.work_dir / "download.bundle"; }

 private:
  PullResult request();
  PullOptions options_;
  std::uint32_t failures_ = 0;
  std::minstd_rand jitter_{std::random_device{}()};
};

}  // namespace kiosk::update
