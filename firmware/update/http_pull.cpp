#include "firmware/update/http_pull.hpp"

#include <curl/curl.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>

#include "core/file_io.hpp"
#include "firmware/update/durable_fs.hpp"

namespace kiosk::update {
namespace {

std::string read_small(const std::filesystem::path& p) {
  auto t = read_file_text(p.string());
  return t ? *t : std::string{};
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == '\n' || s.back() == ' ')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && s[b] == ' ') ++b;
  return s.substr(b);
}

bool header_is(const std::string& line, const char* name) {
  const std::size_t n = std::strlen(name);
  return line.size() > n && strncasecmp(line.c_str(), name, n) == 0 && line[n] == ':';
}

// What one transfer learns from its headers and where its body goes.
struct Transfer {
  std::filesystem::path part, part_etag;
  std::uint64_t have = 0;  // bytes of the part file before this request
  long status = 0;
  std::string etag;
  std::int64_t range_start = -1;
  int fd = -1;
  bool body_started = false;
  std::uint64_t received = 0;
  std::string error;

  static std::size_t on_header(char* data, std::size_t size, std::size_t count, void* self) {
    auto& t = *static_cast<Transfer*>(self);
    const std::string line = trim(std::string(data, size * count));
    if (line.rfind("HTTP/", 0) == 0) {  // a new response (after a redirect or 100-continue)
      t.status = std::atol(line.c_str() + line.find(' ') + 1);
      t.etag.clear();
      t.range_start = -1;
    } else if (header_is(line, "etag")) {
      t.etag = trim(line.substr(5));
    } else if (header_is(line, "content-range")) {
      const auto bytes = line.find("bytes ");
      if (bytes != std::string::npos) t.range_start = std::atoll(line.c_str() + bytes + 6);
    }
    return size * count;
  }

  bool open_body() {
    body_started = true;
    if (status == 206) {
      if (range_start != static_cast<std::int64_t>(have)) {
        error = "server resumed at byte " + std::to_string(range_start) + ", expected " + std::to_string(have);
        return false;
      }
      fd = ::open(part.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    } else {
      have = 0;  // a whole new body: start over
      ::unlink(part_etag.c_str());
      fd = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      // Only a body with an ETag can be resumed later (If-Range needs a validator).
      if (fd >= 0 && !etag.empty() && !replace_file_text(part_etag, etag)) {
        error = part_etag.string() + ": cannot write";
        return false;
      }
    }
    if (fd < 0) error = part.string() + ": " + std::strerror(errno);
    return fd >= 0;
  }

  static std::size_t on_body(char* data, std::size_t size, std::size_t count, void* self) {
    auto& t = *static_cast<Transfer*>(self);
    const std::size_t n = size * count;
    if (t.status != 200 && t.status != 206) return n;  // an error page: not kept
    if (!t.body_started && !t.open_body()) return 0;
    for (std::size_t done = 0; done < n;) {
      const ssize_t w = ::write(t.fd, data + done, n - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        t.error = t.part.string() + ": write: " + std::strerror(errno);
        return 0;
      }
      done += static_cast<std::size_t>(w);
    }
    t.received += n;
    return n;
  }
};

void curl_init_once() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

}  // namespace

HttpPuller::HttpPuller(PullOptions options) : options_(std::move(options)) { curl_init_once(); }

PullResult HttpPuller::fetch() {
  std::error_code ec;
  if (std::filesystem::exists(bundle_path(), ec)) {
    PullResult r;
    r.outcome = PullOutcome::downloaded;
    r.bundle = bundle_path();
    r.message = "a complete download is waiting";
    return r;
  }
  PullResult r = request();
  failures_ = r.outcome == PullOutcome::failed ? failures_ + 1 : 0;
  return r;
}

std::uint32_t HttpPuller::next_delay_ms() {
  if (failures_ == 0) return 0;
  const std::uint64_t base =
      std::min<std::uint64_t>(options_.backoff_max_ms,
                              std::uint64_t{options_.backoff_initial_ms} << std::min<std::uint32_t>(failures_ - 1, 20));
  std::uniform_real_distribution<double> spread(0.75, 1.25);
  return static_cast<std::uint32_t>(
      std::min<double>(options_.backoff_max_ms, static_cast<double>(base) * spread(jitter_)));
}

void HttpPuller::forget_download() {
  std::error_code ec;
  std::filesystem::remove(bundle_path(), ec);
}

PullResult HttpPuller::request() {
  PullResult r;
  std::error_code ec;
  std::filesystem::create_directories(options_.work_dir, ec);
  Transfer t;
  t.part = part_path();
  t.part_etag = options_.work_dir / "download.part.etag";
  const std::string part_etag = trim(read_small(t.part_etag));
  const auto part_size = std::filesystem::exists(t.part, ec) ? std::filesystem::file_size(t.part, ec) : 0;
  if (!part_etag.empty() && part_size > 0) t.have = part_size;
  const std::string done_etag = trim(read_small(options_.work_dir / "download.etag"));

  CURL* curl = curl_easy_init();
  if (!curl) return {PullOutcome::failed, {}, 0, 0, 0, "curl_easy_init failed"};
  curl_slist* headers = nullptr;
  if (t.have > 0) {
    headers = curl_slist_append(headers, ("If-Range: " + part_etag).c_str());
    curl_easy_setopt(curl, CURLOPT_RANGE, (std::to_string(t.have) + "-").c_str());
  } else if (!done_etag.empty()) {
    headers = curl_slist_append(headers, ("If-None-Match: " + done_etag).c_str());
  }
  curl_easy_setopt(curl, CURLOPT_URL, options_.url.c_str());
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl, CURLOPT_REDIR_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 1L);
  curl_easy_setopt(curl, CURLOPT_MAXREDIRS, 5L);
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, options_.connect_timeout_ms);
  curl_easy_setopt(curl, CURLOPT_LOW_SPEED_LIMIT, 1L);
  curl_easy_setopt(curl, CURLOPT_LOW_SPEED_TIME, options_.stall_timeout_s);
  if (!options_.pinned_ca_file.empty()) {
    curl_easy_setopt(curl, CURLOPT_CAINFO, options_.pinned_ca_file.c_str());
    curl_easy_setopt(curl, CURLOPT_CAPATH, nullptr);
  }
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, &Transfer::on_header);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &t);
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, &Transfer::on_body);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &t);
  const CURLcode code = curl_easy_perform(curl);
  curl_off_t content_length = -1;
  curl_easy_getinfo(curl, CURLINFO_CONTENT_LENGTH_DOWNLOAD_T, &content_length);
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);

  r.http_status = t.status;
  r.bytes_received = t.received;
  r.resumed_from = t.status == 206 ? t.have : 0;
  Status closed;
  if (t.fd >= 0) {
    if (::fsync(t.fd) != 0) closed = make_error(t.part.string() + ": fsync: " + std::strerror(errno));
    ::close(t.fd);
  }
  if (code != CURLE_OK) {
    r.message = options_.url + ": " + (t.error.empty() ? curl_easy_strerror(code) : t.error);
    if (t.status == 206 && !t.error.empty()) std::filesystem::remove(t.part, ec);  // a part we cannot continue
    return r;
  }
  if (t.status == 304) return {PullOutcome::not_modified, {}, 0, 0, 304, options_.url + ": not modified"};
  if (t.status == 416) {  // our part does not fit the file any more: start over next time
    std::filesystem::remove(t.part, ec);
    std::filesystem::remove(t.part_etag, ec);
    r.message = options_.url + ": range not satisfiable; the partial download was dropped";
    return r;
  }
  if (t.status != 200 && t.status != 206) {
    r.message = options_.url + ": HTTP " + std::to_string(t.status);
    return r;
  }
  if (!closed) {
    r.message = closed.error().message;
    return r;
  }
  if (!t.body_started && !t.open_body()) {  // an empty 200 body still makes a (bad) file
    r.message = t.error;
    return r;
  }
  const std::uint64_t total = t.have + t.received;
  if (content_length >= 0 && static_cast<std::uint64_t>(content_length) != t.received) {
    r.message = options_.url + ": body ended after " + std::to_string(t.received) + " of " +
                std::to_string(content_length) + " bytes";
    return r;
  }
  if (Status s = rename_durably(t.part, bundle_path()); !s) {
    r.message = s.error().message;
    return r;
  }
  (void)replace_file_text(options_.work_dir / "download.etag", t.etag);
  std::filesystem::remove(t.part_etag, ec);
  r.outcome = PullOutcome::downloaded;
  r.bundle = bundle_path();
  r.message = options_.url + ": " + std::to_string(total) + " bytes" +
              (r.resumed_from ? " (resumed at byte " + std::to_string(r.resumed_from) + ")" : "");
  return r;
}

}  // namespace kiosk::update
