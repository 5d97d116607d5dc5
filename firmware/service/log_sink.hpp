// Where log records go: the systemd journal (structured: MESSAGE, PRIORITY, MESSAGE_ID,
// SYSLOG_IDENTIFIER and the KIOSK_* fields, through libsystemd's sd_journal_sendv) when stderr
// is the journal's stream (JOURNAL_STREAM names stderr's device and inode, systemd.exec(5)),
// otherwise stderr as text. Sinks are called on the logger thread only.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <sys/uio.h>
#include <vector>

#include "firmware/service/log_catalog.hpp"

namespace kiosk::firmware {

class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void write(const LogRecord& record) = 0;
};

// The journal's fields for a record, "KEY=value" each, in the order sent (tested on their own).
std::vector<std::string> journal_fields(const LogRecord& record, std::string_view identifier);

class JournalSink final : public LogSink {
 public:
  void write(const LogRecord& record) override;
};

// Text lines: "guide-appliance: message" (plain), or "<6>guide-appliance: message" with the
// priority as sd-daemon(3)'s prefix, for a stream a supervisor parses.
class StderrSink final : public LogSink {
 public:
  enum class Style { kPlain, kPriorityPrefix };
  explicit StderrSink(Style style, std::FILE* out = stderr) : style_(style), out_(out) {}
  void write(const LogRecord& record) override;
  static std::string line(const LogRecord& record, Style style);

 private:
  Style style_;
  std::FILE* out_;
};

// True when JOURNAL_STREAM's "device:inode" is stderr's (systemd connected it to the journal).
bool stderr_is_journal();
// The journal when stderr is its stream, plain stderr otherwise.
std::unique_ptr<LogSink> default_log_sink();

}  // namespace kiosk::firmware
