#include "firmware/update/content_run.hpp"

#include "firmware/update/slot_manifest.hpp"
#include "update/bundle_writer.hpp"

namespace kiosk::update {
namespace {

ContentChoice choice_of(const UpdateConfig& config, const SlotState& s, std::string note) {
  return {s.active, config.slot_dir(s.active), s.active_version, s.trial, std::move(note)};
}

// Back to the previous content; the slot we leave is not kept as a fallback.
Result<SlotState> fall_back(const UpdateConfig& config, SlotState s, const std::string& source,
                            const std::string& why) {
  if (!s.has_previous || (s.previous == Slot::factory && config.factory_content.empty()))
    return make_error("content v" + std::to_string(s.active_version) + " in slot " + slot_name(s.active) + " failed (" +
                      why + ") and there is nothing to fall back to");
  const std::uint64_t failed_version = s.active_version;
  const Slot failed_slot = s.active;
  s.active = s.previous;
  s.active_version = s.previous_version;
  s.has_previous = false;
  s.previous_version = 0;
  s.trial = false;
  s.boot_attempts = 0;
  s.last = {utc_now_iso8601(), source, Outcome::rolled_back, failed_version,
            "rolled back from slot " + std::string(slot_name(failed_slot)) + " (v" + std::to_string(failed_version) +
                ") to slot " + slot_name(s.active) + " (v" + std::to_string(s.active_version) + "): " + why};
  if (Status st = write_state(config.state_path(), s); !st) return st.error();
  return s;
}

}  // namespace

Result<ContentChoice> start_content_run(const UpdateConfig& config) {
  auto lock = StateLock::acquire(config.content_root());
  if (!lock) return lock.error();
  auto state = read_state(config.state_path());
  if (!state) return state.error();
  SlotState s = *state;
  std::string note;
  if (s.active != Slot::factory) {
    if (auto slot = verify_slot(config.slot_dir(s.active)); !slot || slot->content_version != s.active_version) {
      const std::string why = slot ? "slot manifest has another version" : slot.error().message;
      auto back = fall_back(config, s, "boot", "slot damaged: " + why);
      if (!back) return back.error();
      return choice_of(config, *back, back->last.message);
    }
  }
  if (s.trial) {
    if (s.boot_attempts >= config.max_trial_runs) {
      auto back = fall_back(config, s, "boot",
                            std::to_string(s.boot_attempts) + " runs without a health check (crashed each time)");
      if (!back) return back.error();
      return choice_of(config, *back, back->last.message);
    }
    ++s.boot_attempts;
    if (Status st = write_state(config.state_path(), s); !st) return st.error();
    note = "trial run " + std::to_string(s.boot_attempts) + " of " + std::to_string(config.max_trial_runs);
  }
  return choice_of(config, s, note);
}

Status mark_good(const UpdateConfig& config) {
  auto lock = StateLock::acquire(config.content_root());
  if (!lock) return lock.error();
  auto state = read_state(config.state_path());
  if (!state) return state.error();
  if (!state->trial) return {};
  SlotState s = *state;
  s.trial = false;
  s.boot_attempts = 0;
  s.last = {utc_now_iso8601(), "health", Outcome::marked_good, s.active_version,
            "health check passed on slot " + std::string(slot_name(s.active))};
  return write_state(config.state_path(), s);
}

Result<ContentChoice> roll_back(const UpdateConfig& config, const std::string& reason) {
  auto lock = StateLock::acquire(config.content_root());
  if (!lock) return lock.error();
  auto state = read_state(config.state_path());
  if (!state) return state.error();
  auto back = fall_back(config, *state, "health", reason);
  if (!back) return back.error();
  return choice_of(config, *back, back->last.message);
}

}  // namespace kiosk::update
