#include "firmware/update/slot_state.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <map>
#include <sstream>

#include "core/file_io.hpp"
#include "firmware/update/durable_fs.hpp"

namespace kiosk::update {
namespace {

constexpr const char* kHeader = "kiosk-content-state 1";
const char* const kKeys[] = {"active",      "active-version", "previous",        "previous-version",
                             "trial",       "boot-attempts",  "highest-version", "last-time",
                             "last-source", "last-outcome",   "last-version",    "last-message"};

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

bool to_u64(const std::string& s, std::uint64_t& out) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc{} && p == s.data() + s.size();
}

bool to_slot(const std::string& s, Slot& out) {
  for (Slot k : {Slot::factory, Slot::a, Slot::b})
    if (s == slot_name(k)) {
      out = k;
      return true;
    }
  return false;
}

bool to_outcome(const std::string& s, Outcome& out) {
  for (Outcome k : {Outcome::none, Outcome::installed, Outcome::refused, Outcome::rolled_back, Outcome::marked_good})
    if (s == outcome_name(k)) {
      out = k;
      return true;
    }
  return false;
}

}  // namespace

const char* slot_name(Slot slot) {
  switch (slot) {
    case Slot::factory:
      return "factory";
    case Slot::a:
      return "a";
    case Slot::b:
      return "b";
  }
  return "?";
}

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::none:
      return "none";
    case Outcome::installed:
      return "installed";
    case Outcome::refused:
      return "refused";
    case Outcome::rolled_back:
      return "rolled-back";
    case Outcome::marked_good:
      return "marked-good";
  }
  return "?";
}

std::string format_state(const SlotState& s) {
  std::ostringstream o;
  o << kHeader << "\n"
    << "active " << slot_name(s.active) << "\n"
    << "active-version " << s.active_version << "\n"
    << "previous " << (s.has_previous ? slot_name(s.previous) : "none") << "\n"
    << "previous-version " << s.previous_version << "\n"
    << "trial " << (s.trial ? "yes" : "no") << "\n"
    << "boot-attempts " << s.boot_attempts << "\n"
    << "highest-version " << s.highest_version << "\n"
    << "last-time " << (s.last.time.empty() ? "-" : one_line(s.last.time)) << "\n"
    << "last-source " << (s.last.source.empty() ? "-" : one_line(s.last.source)) << "\n"
    << "last-outcome " << outcome_name(s.last.outcome) << "\n"
    << "last-version " << s.last.version << "\n"
    << "last-message " << (s.last.message.empty() ? "-" : one_line(s.last.message)) << "\n";
  return o.str();
}

Result<SlotState> parse_state(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return make_error(name + ": not a content state file");
  std::map<std::string, std::string> values;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    if (space == std::string::npos) return make_error(name + ": line \"" + line + "\" has no value");
    const std::string key = line.substr(0, space);
    bool known = false;
    for (const char* k : kKeys) known |= key == k;
    if (!known) return make_error(name + ": unknown key \"" + key + "\"");
    if (!values.emplace(key, line.substr(space + 1)).second) return make_error(name + ": key \"" + key + "\" twice");
  }
  for (const char* k : kKeys)
    if (!values.count(k)) return make_error(name + ": key \"" + std::string(k) + "\" missing");
  SlotState s;
  std::uint64_t attempts = 0;
  const auto text_of = [&](const char* k) { return values[k] == "-" ? std::string{} : values[k]; };
  bool ok = to_slot(values["active"], s.active) && to_u64(values["active-version"], s.active_version) &&
            to_u64(values["previous-version"], s.previous_version) && to_u64(values["boot-attempts"], attempts) &&
            to_u64(values["highest-version"], s.highest_version) &&
            to_outcome(values["last-outcome"], s.last.outcome) && to_u64(values["last-version"], s.last.version) &&
            (values["trial"] == "yes" || values["trial"] == "no");
  s.has_previous = values["previous"] != "none";
  if (s.has_previous) ok = ok && to_slot(values["previous"], s.previous);
  if (!ok || attempts > 1000) return make_error(name + ": a value is out of range");
  s.trial = values["trial"] == "yes";
  s.boot_attempts = static_cast<std::uint32_t>(attempts);
  s.last.time = text_of("last-time");
  s.last.source = text_of("last-source");
  s.last.message = text_of("last-message");
  return s;
}

Result<StateLock> StateLock::acquire(const std::filesystem::path& content_root) {
  std::error_code ec;
  std::filesystem::create_directories(content_root, ec);
  if (ec) return make_error(content_root.string() + ": " + ec.message());
  const auto path = content_root / "lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return make_error(path.string() + ": " + std::strerror(errno));
  while (::flock(fd, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const int err = errno;
    ::close(fd);
    return make_error(path.string() + ": lock: " + std::strerror(err));
  }
  return StateLock(fd);
}

StateLock::~StateLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

Result<SlotState> read_state(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return SlotState{};
  auto text = read_file_text(path.string());
  if (!text) return text.error();
  return parse_state(*text, path.string());
}

Status write_state(const std::filesystem::path& path, const SlotState& state) {
  return replace_file_text(path, format_state(state));
}

}  // namespace kiosk::update
