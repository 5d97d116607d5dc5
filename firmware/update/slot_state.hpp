// The content state on the data partition: which slot runs, which is the fallback, whether the
// running content is still on trial (switched to, not yet healthy) and how many boots it has had,
// and what the last update attempt did. <content>/state, text, replaced atomically (temp, fsync,
// rename, folder fsync): the rename is the one commit point of every switch.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/result.hpp"

namespace kiosk::update {

// "factory" is the read-only content the firmware ships with (--content), version 0.
enum class Slot { factory, a, b };
const char* slot_name(Slot slot);

enum class Outcome { none, installed, refused, rolled_back, marked_good };
const char* outcome_name(Outcome outcome);

struct Attempt {
  std::string time;    // UTC, ISO 8601
  std::string source;  // "inbox:FILE", "usb:FILE", "http:URL", "file:FILE", "boot", "health"
  Outcome outcome = Outcome::none;
  std::uint64_t version = 0;  // the bundle's content version (0 when unknown)
  std::string message;        // one line: what was wrong, or what was done
};

struct SlotState {
  Slot active = Slot::factory;
  std::uint64_t active_version = 0;
  bool has_previous = false;  // a fallback to roll back to
  Slot previous = Slot::factory;
  std::uint64_t previous_version = 0;
  bool trial = false;                 // switched to, health not yet confirmed
  std::uint32_t boot_attempts = 0;    // runs started on trial content
  std::uint64_t highest_version = 0;  // highest content version ever installed
  Attempt last;
};

std::string format_state(const SlotState& state);
Result<SlotState> parse_state(const std::string& text, const std::string& name);

// Serialises every read-modify-write of the state between threads and processes (the update
// agent, the content swap, kiosk-update): an exclusive flock on <content>/lock, released by the
// kernel when a holder dies.
class StateLock {
 public:
  static Result<StateLock> acquire(const std::filesystem::path& content_root);
  StateLock(StateLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  StateLock& operator=(StateLock&&) = delete;
  ~StateLock();

 private:
  explicit StateLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// A missing file is the initial state (factory content); a damaged one is an error.
Result<SlotState> read_state(const std::filesystem::path& path);
Status write_state(const std::filesystem::path& path, const SlotState& state);

}  // namespace kiosk::update
