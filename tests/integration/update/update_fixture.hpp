// Shared by the update integration tests: a scratch data folder, a key pair, bundles made from
// the default content (build/data/motion.blob, map.blob), blobs damaged and re-sealed (section
// and header hashes recomputed, so only semantic validation can catch them), and a way to run
// kiosk-update as a separate process.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "blob/reader.hpp"
#include "blob/writer.hpp"
#include "firmware/update/content_run.hpp"
#include "core/file_io.hpp"
#include "firmware/update/installer.hpp"
#include "firmware/update/slot_manifest.hpp"
#include "update/bundle_writer.hpp"
#include "update/keys.hpp"

namespace kiosk::update::testing {

namespace fs = std::filesystem;

inline fs::path default_content() { return fs::path(KIOSK_BUILD_DIR) / "data"; }
inline std::string text_of(const fs::path& path) {
  auto text = read_file_text(path.string());
  return text ? *text : std::string{};
}
inline std::string kiosk_update_bin() { return std::string(KIOSK_BIN_DIR) + "/kiosk-update"; }

// Copies blob `bytes` with section `tag` changed by `edit` (as raw bytes), every hash recomputed.
inline std::vector<std::byte> reseal(std::span<const std::byte> bytes, std::uint32_t tag,
                                     const std::function<void(std::vector<std::byte>&)>& edit) {
  auto view = blob::BlobView::open(bytes, "reseal");
  EXPECT_TRUE(view) << view.error().message;
  blob::BlobWriter w(view->header().kind);
  w.set_content_version(view->header().content_version);
  w.set_build_id(std::span<const std::uint8_t, 16>(view->header().build_id, 16));
  for (const auto& e : view->sections()) {
    auto s = *view->section(e.tag);
    std::vector<std::byte> copy(s.begin(), s.end());
    if (e.tag == tag) edit(copy);
    w.add_section(e.tag, copy, e.element_count);
  }
  auto out = w.finish();
  EXPECT_TRUE(out) << out.error().message;
  return *out;
}

// Edits record `index` of a section of T records.
template <class T>
std::function<void(std::vector<std::byte>&)> edit_record(std::size_t index, std::function<void(T&)> change) {
  return [=](std::vector<std::byte>& bytes) {
    T record;
    std::memcpy(&record, bytes.data() + index * sizeof(T), sizeof(T));
    change(record);
    std::memcpy(bytes.data() + index * sizeof(T), &record, sizeof(T));
  };
}

struct BundleOptions {
  std::uint64_t version = 1;
  std::string min_firmware = "1.0";
  bool rollback = false;
  std::string motion, map;         // empty: the default content
  const SecretKey* key = nullptr;  // nullptr: the fixture's key
  bool unsigned_bundle = false;
};

class UpdateFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(default_content() / "motion.blob") || !fs::exists(default_content() / "map.blob"))
      GTEST_SKIP() << "default content not built (cmake --build build --target default_motion default_map)";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("kiosk_update_" + std::string(info->name()) + "." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "data");
    fs::create_directories(dir_ / "bundles");
    keys_ = generate_key_pair();
    config_.data_dir = dir_ / "data";
    config_.factory_content = default_content();
    config_.trusted_keys = {keys_.public_key};
    config_.firmware_version = *parse_firmware_version("1.0");
    ASSERT_TRUE(write_key_pair((dir_ / "keys").string(), keys_));
  }
  void TearDown() override {
    if (!dir_.empty() && !::testing::Test::HasFailure()) fs::remove_all(dir_);
  }

  std::string bundle(const BundleOptions& o, const std::string& name = "") {
    BundleSpec spec;
    spec.content_version = o.version;
    spec.min_firmware = *parse_firmware_version(o.min_firmware);
    spec.rollback = o.rollback;
    spec.blobs = {{BlobKind::motion, o.motion.empty() ? (default_content() / "motion.blob").string() : o.motion},
                  {BlobKind::map, o.map.empty() ? (default_content() / "map.blob").string() : o.map}};
    if (!o.unsigned_bundle) spec.key = o.key ? *o.key : keys_.secret_key;
    const std::string out =
        (dir_ / "bundles" / (name.empty() ? "v" + std::to_string(o.version) + ".bundle" : name)).string();
    auto m = write_bundle(spec, out);
    EXPECT_TRUE(m) << m.error().message;
    return out;
  }

  // A damaged copy of a default blob, re-sealed, written under bundles/.
  std::string damaged(const char* blob_name, std::uint32_t tag,
                      const std::function<void(std::vector<std::byte>&)>& edit) {
    auto original = read_file_bytes((default_content() / blob_name).string());
    auto bytes = reseal(*original, tag, edit);
    const std::string out =
        (dir_ / "bundles" / ("damaged-" + std::to_string(damage_count_++) + "-" + blob_name)).string();
    EXPECT_TRUE(write_file_atomic(out, bytes));
    return out;
  }

  SlotState state() const { return *read_state(config_.state_path()); }

  // Runs kiosk-update with `args` (after the command); returns the exit status, stdout+stderr in `output`.
  int run_tool(const std::vector<std::string>& args, std::string* output = nullptr,
               const std::vector<std::string>& prefix = {}) {
    const std::string log = (dir_ / "tool.log").string();
    std::string cmd;
    for (const auto& p : prefix) cmd += "'" + p + "' ";
    cmd += "'" + kiosk_update_bin() + "'";
    for (const auto& a : args) cmd += " '" + a + "'";
    cmd += " >'" + log + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    if (output) {
      auto text = read_file_text(log);
      *output = text ? *text : std::string{};
    }
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }

  std::vector<std::string> common_args() const {
    return {"--data",
            config_.data_dir.string(),
            "--key",
            (dir_ / "keys/bundle.pub").string(),
            "--firmware-version",
            "1.0",
            "--factory",
            default_content().string()};
  }

  fs::path dir_;
  KeyPair keys_;
  UpdateConfig config_;
  int damage_count_ = 0;
};

}  // namespace kiosk::update::testing
