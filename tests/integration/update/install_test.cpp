// The installer on the default content: installs switch slots atomically; every refusal names
// what is wrong and leaves the running content and its slot untouched; boot counting and the
// health check roll back to the previous slot and record why.
#include <fstream>
#include <limits>

#include "firmware/update/local_sources.hpp"
#include "map/map_format.hpp"
#include "motion/motion_format.hpp"
#include "update/bundle_reader.hpp"
#include "firmware/update/update_agent.hpp"
#include "update_fixture.hpp"
#include "firmware/update/update_status.hpp"

namespace kiosk::update::testing {
namespace {

class Install : public UpdateFixture {
 protected:
  // Installs v1 and marks it good: the "running content" the refusals must not touch.
  void install_running(std::uint64_t version = 1) {
    auto done = install_bundle(config_, bundle({.version = version}), "test");
    ASSERT_TRUE(done) << done.error().message;
    ASSERT_TRUE(mark_good(config_));
  }

  void expect_refused(const std::string& bundle_path, const std::string& why) {
    const SlotState before = state();
    auto done = install_bundle(config_, bundle_path, "test");
    ASSERT_FALSE(done) << bundle_path << " was installed";
    EXPECT_NE(done.error().message.find(why), std::string::npos) << done.error().message;
    const SlotState after = state();
    EXPECT_EQ(after.active, before.active);
    EXPECT_EQ(after.active_version, before.active_version);
    EXPECT_EQ(after.trial, before.trial);
    EXPECT_EQ(after.last.outcome, Outcome::refused);
    auto slot = verify_slot(config_.slot_dir(after.active));
    ASSERT_TRUE(slot) << slot.error().message;
    EXPECT_EQ(slot->content_version, before.active_version);
  }

  std::string flipped(const std::string& path, std::uint64_t offset) {
    auto bytes = *read_file_bytes(path);
    bytes.at(offset) ^= std::byte{0x01};
    const std::string out = path + ".flipped" + std::to_string(offset);
    EXPECT_TRUE(write_file_atomic(out, bytes));
    return out;
  }
};

TEST_F(Install, SwitchesBetweenSlotsAndKeepsTheFallback) {
  auto v1 = install_bundle(config_, bundle({.version = 1}), "test");
  ASSERT_TRUE(v1) << v1.error().message;
  EXPECT_EQ(v1->slot, Slot::a);
  EXPECT_GT(v1->facts.routes_planned, 0u);
  EXPECT_TRUE(state().trial);
  ASSERT_TRUE(mark_good(config_));
  auto v2 = install_bundle(config_, bundle({.version = 2}), "test");
  ASSERT_TRUE(v2) << v2.error().message;
  EXPECT_EQ(v2->slot, Slot::b);
  const SlotState s = state();
  EXPECT_EQ(s.active, Slot::b);
  EXPECT_EQ(s.previous, Slot::a);
  EXPECT_EQ(s.previous_version, 1u);
  auto run = start_content_run(config_);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->dir, config_.slot_dir(Slot::b));
  EXPECT_TRUE(fs::exists(run->dir / "motion.blob") && fs::exists(run->dir / "map.blob"));
  EXPECT_TRUE(check_content_dir(run->dir));
}

TEST_F(Install, RefusesDamagedAndForeignBundles) {
  install_running();
  const std::string good = bundle({.version = 2});
  const PublicKey trusted[] = {keys_.public_key};
  auto r = BundleReader::open_file(good, trusted);
  ASSERT_TRUE(r);
  const ManifestBlob& motion = *r->manifest().find(BlobKind::motion);
  const ManifestBlob& map = *r->manifest().find(BlobKind::map);
  expect_refused(flipped(good, motion.offset + motion.size / 2), "motion blob: hash mismatch");
  expect_refused(flipped(good, map.offset + map.size - 1), "map blob: hash mismatch");
  expect_refused(flipped(good, sizeof(BundleHeader) + 40), "signature does not match");  // a manifest byte
  const KeyPair stranger = generate_key_pair();
  expect_refused(bundle({.version = 2, .key = &stranger.secret_key}, "stranger.bundle"), "signature does not match");
  expect_refused(bundle({.version = 2, .unsigned_bundle = true}, "unsigned.bundle"), "not signed");
}

TEST_F(Install, RefusesATruncatedBundleAtEvery4KiBBoundary) {
  install_running();
  const std::string good = bundle({.version = 2});
  const std::string path = (dir_ / "bundles/cut.bundle").string();
  fs::copy_file(good, path);
  // Cut the same copy shorter and shorter: every 4 KiB boundary, from the end to nothing.
  const auto size = fs::file_size(good);
  int cuts = 0;
  for (std::uint64_t cut = (size - 1) / 4096 * 4096;; cut -= 4096, ++cuts) {
    ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(cut)), 0);
    expect_refused(path, "truncated");
    if (HasFailure() || cut == 0) break;
  }
  EXPECT_GT(cuts, 10);
}

TEST_F(Install, RefusesDowngradeReplayAndTooNewContent) {
  install_running(5);
  expect_refused(bundle({.version = 5}, "replay.bundle"), "already installed");
  expect_refused(bundle({.version = 4}), "downgrade refused");
  expect_refused(bundle({.version = 3, .rollback = true}), "does not allow rollback bundles");
  expect_refused(bundle({.version = 6, .min_firmware = "1.1"}), "needs firmware 1.1");
}

TEST_F(Install, AnExplicitRollbackBundleIsAcceptedWhenTheBoardAllowsIt) {
  install_running(5);
  config_.allow_rollback_bundles = true;
  expect_refused(bundle({.version = 4}), "downgrade refused");  // not signed as a rollback
  auto done = install_bundle(config_, bundle({.version = 3, .rollback = true}), "test");
  ASSERT_TRUE(done) << done.error().message;
  EXPECT_EQ(state().active_version, 3u);
  EXPECT_EQ(state().highest_version, 5u);
}

TEST_F(Install, AnotherInstallWaitsForTheHealthCheck) {
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 1}), "test"));
  expect_refused(bundle({.version = 2}), "still on trial");
}

TEST_F(Install, RefusesBlobsThatBreakTheirInvariantsDespiteRightHashes) {
  install_running();
  using namespace kiosk::motion;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  struct Case {
    const char* what;
    std::string motion, map;
    const char* why;
  };
  std::vector<Case> cases = {
      {"transition to nowhere",
       damaged("motion.blob", kTagGraphEdges,
               edit_record<TransitionRecord>(0, [](auto& t) { t.to_frame = 0x7fffffff; })),
       "", "GEDG"},
      {"negative transition distance",
       damaged("motion.blob", kTagGraphEdges, edit_record<TransitionRecord>(1, [](auto& t) { t.distance_m = -1; })), "",
       "GEDG"},
      {"pose not finite", damaged("motion.blob", kTagGuideRoot, edit_record<Float3>(3, [&](auto& p) { p.y = nan; })),
       "", "GRTP"},
      {"joint parent out of range",
       damaged("motion.blob", kTagSkeleton, edit_record<JointRecord>(2, [](auto& j) { j.parent = 40000; })), "",
       "SKEL"},
      {"map edge to a missing node", "",
       damaged("map.blob", map::kTagEdges, edit_record<map::EdgeRecord>(0, [](auto& e) { e.to = 1u << 30; })), "EDGE"},
      {"map cost NaN", "",
       damaged("map.blob", map::kTagEdges, edit_record<map::EdgeRecord>(2, [&](auto& e) { e.cost = nan; })), "EDGE"},
      {"map length negative", "",
       damaged("map.blob", map::kTagEdges, edit_record<map::EdgeRecord>(4, [](auto& e) { e.length_m = -3; })), "EDGE"},
      {"destination node out of range", "",
       damaged("map.blob", map::kTagDestinations,
               edit_record<map::DestinationRecord>(0, [](auto& d) { d.node = 1u << 31; })),
       "DEST"},
  };
  const std::uint64_t version = 2;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string damaged_bundle = bundle({.version = version, .motion = c.motion, .map = c.map}, "damaged.bundle");
    expect_refused(damaged_bundle, c.why);
    EXPECT_NE(state().last.message.find("content refused"), std::string::npos) << state().last.message;
  }
}

TEST_F(Install, ThreeCrashesInARowOnNewContentBootTheOldSlot) {
  install_running(1);
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 2}), "test"));
  for (int run = 1; run <= 3; ++run) {  // each run "crashes": never reaches mark_good()
    auto c = start_content_run(config_);
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_EQ(c->version, 2u);
    EXPECT_TRUE(c->trial);
  }
  auto c = start_content_run(config_);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->slot, Slot::a);
  EXPECT_EQ(c->version, 1u);
  EXPECT_FALSE(c->trial);
  const SlotState s = state();
  EXPECT_EQ(s.last.outcome, Outcome::rolled_back);
  EXPECT_NE(s.last.message.find("3 runs without a health check"), std::string::npos) << s.last.message;
  EXPECT_FALSE(s.has_previous);  // the slot that failed is no fallback
}

TEST_F(Install, AFailedHealthCheckRollsBackAndSaysWhy) {
  install_running(1);
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 2}), "test"));
  ASSERT_TRUE(start_content_run(config_));
  auto back = roll_back(config_, "frames did not render");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->slot, Slot::a);
  EXPECT_EQ(back->version, 1u);
  EXPECT_NE(status_text(state()).find("rolled-back v2 from health"), std::string::npos) << status_text(state());
  EXPECT_NE(state().last.message.find("frames did not render"), std::string::npos);
}

TEST_F(Install, ADamagedSlotIsNotRun) {
  install_running(1);
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 2}), "test"));
  ASSERT_TRUE(mark_good(config_));
  {
    std::fstream f(config_.slot_dir(Slot::b) / "map.blob", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  auto c = start_content_run(config_);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->slot, Slot::a);
  EXPECT_NE(c->note.find("slot damaged"), std::string::npos) << c->note;
}

TEST_F(Install, TheAgentTakesBundlesFromTheInboxAndFromANewlyMountedStick) {
  fs::create_directories(dir_ / "inbox");
  fs::create_directories(dir_ / "stick");
  fs::copy_file(bundle({.version = 1}), dir_ / "inbox/content.bundle");
  const fs::path mountinfo = dir_ / "mountinfo";
  std::ofstream(mountinfo) << "22 1 8:1 / / rw - ext4 /dev/sda1 rw\n";
  UpdateAgent agent(config_, {.inbox = dir_ / "inbox", .usb = true, .mountinfo = mountinfo});
  ASSERT_TRUE(agent.start());
  auto events = agent.poll(0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events[0].installed) << events[0].message;
  EXPECT_FALSE(fs::exists(dir_ / "inbox/content.bundle"));
  ASSERT_TRUE(mark_good(config_));
  fs::copy_file(bundle({.version = 2}), dir_ / "stick/content.bundle");
  std::ofstream(mountinfo) << "22 1 8:1 / / rw - ext4 /dev/sda1 rw\n"
                           << "99 22 8:17 / " << (dir_ / "stick").string() << " rw - vfat /dev/sdb1 rw\n";
  events = agent.poll(5000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events[0].installed) << events[0].message;
  EXPECT_EQ(events[0].source.rfind("usb:", 0), 0u);
  EXPECT_EQ(state().active_version, 2u);
}

TEST_F(Install, TheToolInstallsReportsAndRefusesWithOneLine) {
  std::string out;
  auto args = common_args();
  args.insert(args.begin(), {"install", bundle({.version = 3})});
  ASSERT_EQ(run_tool(args, &out), 0) << out;
  EXPECT_NE(out.find("installed v3 into slot a"), std::string::npos) << out;
  EXPECT_EQ(run_tool({"status", "--data", config_.data_dir.string(), "--verify"}, &out), 0) << out;
  EXPECT_NE(out.find("content: v3 in slot a (on trial"), std::string::npos) << out;
  EXPECT_EQ(run_tool(args, &out), 1);
  EXPECT_NE(out.find("kiosk-update: "), std::string::npos) << out;
  EXPECT_NE(out.find("still on trial"), std::string::npos) << out;
  EXPECT_EQ(run_tool({"status"}, &out), 2);
}

}  // namespace
}  // namespace kiosk::update::testing
