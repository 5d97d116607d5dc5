#include "firmware/service/log_sink.hpp"

#include <sys/stat.h>
#include <systemd/sd-journal.h>
#include <unistd.h>

#include <cstdlib>

namespace kiosk::firmware {
namespace {

constexpr const char* kJournalSocket = "/run/systemd/journal/socket";  // sd-journal's native protocol

}  // namespace

std::vector<std::string> journal_fields(const LogRecord& r, std::string_view identifier) {
  std::vector<std::string> f;
  f.reserve(4 + r.fields.size());
  f.push_back("MESSAGE=" + r.message);
  f.push_back("PRIORITY=" + std::to_string(r.priority));
  f.push_back("MESSAGE_ID=" + std::string(r.message_id));
  f.push_back("SYSLOG_IDENTIFIER=" + std::string(identifier));
  for (const auto& [key, value] : r.fields) f.push_back(key + "=" + value);
  return f;
}

void JournalSink::write(const LogRecord& record) {
  const std::vector<std::string> fields = journal_fields(record, "guide-appliance");
  std::vector<iovec> iov(fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i) iov[i] = {const_cast<char*>(fields[i].data()), fields[i].size()};
  // The journal not there (not running, restarting): sd_journal_sendv drops the entry and says
  // nothing (ENOENT is no error to it), so the socket is looked for first; then the line goes to
  // stderr with its priority prefix, which systemd's stream reader turns back into PRIORITY=.
  if (access(kJournalSocket, F_OK) != 0 || sd_journal_sendv(iov.data(), static_cast<int>(iov.size())) < 0) {
    std::fputs(StderrSink::line(record, StderrSink::Style::kPriorityPrefix).c_str(), stderr);
    std::fflush(stderr);
  }
}

std::string StderrSink::line(const LogRecord& record, Style style) {
  std::string s;
  if (style == Style::kPriorityPrefix) s = "<" + std::to_string(record.priority) + ">";
  return s + "guide-appliance: " + record.message + "\n";
}

void StderrSink::write(const LogRecord& record) {
  std::fputs(line(record, style_).c_str(), out_);
  std::fflush(out_);
}

bool stderr_is_journal() {
  const char* stream = std::getenv("JOURNAL_STREAM");
  if (!stream) return false;
  unsigned long long dev = 0, ino = 0;
  if (std::sscanf(stream, "%llu:%llu", &dev, &ino) != 2) return false;
  struct stat st {};
  if (fstat(STDERR_FILENO, &st) != 0) return false;
  return static_cast<unsigned long long>(st.st_dev) == dev && static_cast<unsigned long long>(st.st_ino) == ino;
}

std::unique_ptr<LogSink> default_log_sink() {
  if (stderr_is_journal()) return std::make_unique<JournalSink>();
  return std::make_unique<StderrSink>(StderrSink::Style::kPlain);
}

}  // namespace kiosk::firmware
