#include "firmware/update/installer.hpp"

#include "firmware/update/durable_fs.hpp"
#include "firmware/update/slot_manifest.hpp"
#include "update/bundle_reader.hpp"
#include "update/bundle_writer.hpp"

namespace kiosk::update {
namespace {

Slot other_slot(Slot active) { return active == Slot::a ? Slot::b : Slot::a; }

// Whether this bundle may replace what runs; an error says why not.
Status check_acceptable(const UpdateConfig& config, const SlotState& state, const Manifest& m,
                        const std::string& name) {
  if (m.min_firmware > config.firmware_version)
    return make_error(name + ": needs firmware " + m.min_firmware.text() + " or newer, this is " +
                      config.firmware_version.text());
  if (state.trial)
    return make_error(name + ": content v" + std::to_string(state.active_version) + " in slot " +
                      slot_name(state.active) + " is still on trial; install after its health check");
  if (m.content_version == state.active_version)
    return make_error(name + ": content v" + std::to_string(m.content_version) +
                      " is already installed (replayed bundle)");
  if (m.content_version < state.active_version) {
    if (!m.rollback)
      return make_error(name + ": content v" + std::to_string(m.content_version) + " is older than the installed v" +
                        std::to_string(state.active_version) + " (downgrade refused)");
    if (!config.allow_rollback_bundles)
      return make_error(name + ": rollback bundle to v" + std::to_string(m.content_version) +
                        " refused: this board does not allow rollback bundles");
  }
  return {};
}

Status write_blob(BundleReader& reader, std::size_t index, const std::filesystem::path& slot_dir, SlotFile& out) {
  const ManifestBlob& b = reader.manifest().blobs[index];
  const auto final_path = slot_dir / blob_file_name(b.kind);
  const auto part_path = final_path.string() + ".part";
  auto writer = DurableWriter::create(part_path);
  if (!writer) return writer.error();
  if (Status s = reader.stream_blob(index, [&](std::span<const std::byte> chunk) { return writer->write(chunk); }); !s)
    return s;
  if (Status s = writer->finish(); !s) return s;
  if (::rename(part_path.c_str(), final_path.c_str()) != 0) return make_error(final_path.string() + ": rename failed");
  out = {blob_file_name(b.kind), b.size, b.hash};
  return {};
}

// Everything up to (not including) the switch; the target slot is scratch until then.
Result<ContentFacts> fill_slot(BundleReader& reader, const std::filesystem::path& slot_dir) {
  if (Status s = empty_dir(slot_dir); !s) return s.error();
  SlotManifest slot{reader.manifest().content_version, {}};
  for (std::size_t i = 0; i < reader.manifest().blobs.size(); ++i) {
    SlotFile file;
    if (Status s = write_blob(reader, i, slot_dir, file); !s) return s.error();
    slot.files.push_back(file);
  }
  if (Status s = fsync_dir(slot_dir); !s) return s.error();
  auto facts = check_content_dir(slot_dir);
  if (!facts) return make_error(reader.name() + ": content refused: " + facts.error().message);
  if (Status s = replace_file_text(slot_dir / kSlotManifestName, format_slot_manifest(slot)); !s) return s.error();
  return facts;
}

void record_refusal(const UpdateConfig& config, SlotState state, const std::string& source, std::uint64_t version,
                    const std::string& why) {
  state.last = {utc_now_iso8601(), source, Outcome::refused, version, why};
  (void)write_state(config.state_path(), state);  // best effort: a full disk must not hide the refusal's cause
}

}  // namespace

Result<Installed> install_bundle(const UpdateConfig& config, const std::filesystem::path& bundle,
                                 const std::string& source) {
  auto lock = StateLock::acquire(config.content_root());
  if (!lock) return lock.error();
  auto state = read_state(config.state_path());
  if (!state) return state.error();
  auto reader = BundleReader::open_file(bundle.string(), config.trusted_keys);
  if (!reader) {
    record_refusal(config, *state, source, 0, reader.error().message);
    return reader.error();
  }
  const Manifest& m = reader->manifest();
  if (Status s = check_acceptable(config, *state, m, bundle.string()); !s) {
    record_refusal(config, *state, source, m.content_version, s.error().message);
    return s.error();
  }
  const Slot target = other_slot(state->active);
  SlotState next = *state;
  if (next.has_previous && next.previous == target) {
    // The fallback is about to be overwritten: forget it first, durably.
    next.has_previous = !config.factory_content.empty();
    next.previous = Slot::factory;
    next.previous_version = 0;
    if (Status s = write_state(config.state_path(), next); !s) return s.error();
  }
  auto facts = fill_slot(*reader, config.slot_dir(target));
  if (!facts) {
    record_refusal(config, next, source, m.content_version, facts.error().message);
    return facts.error();
  }
  SlotState switched = next;
  switched.previous = state->active;
  switched.previous_version = state->active_version;
  switched.has_previous = state->active != Slot::factory || !config.factory_content.empty();
  switched.active = target;
  switched.active_version = m.content_version;
  switched.trial = true;
  switched.boot_attempts = 0;
  switched.highest_version = std::max(state->highest_version, m.content_version);
  switched.last = {utc_now_iso8601(), source, Outcome::installed, m.content_version,
                   "installed into slot " + std::string(slot_name(target)) + " (" +
                       std::to_string(facts->destinations) + " routes planned)"};
  if (Status s = write_state(config.state_path(), switched); !s) return s.error();  // the commit point
  return Installed{target, m.content_version, *facts};
}

}  // namespace kiosk::update
