#include <gtest/gtest.h>

#include <cerrno>

#include "fake_kms_io.hpp"
#include "hal/display_kms/kms_presenter.hpp"

namespace kiosk::hal::kms {
namespace {

using testing::bochs_like_device;
using testing::FakeKmsIo;

struct Rig {
  FakeKmsIo io;
  KmsPresenter presenter;
  Rig() : presenter(io, initial(), {}) { io.device = bochs_like_device(); }
  static OutputChoice initial() {
    auto o = pick_output(bochs_like_device(), "", {});
    return *o;
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(presenter.present());
      io.clock_ns += 33'333'333;
    }
  }
  void unplug() {
    io.device.connectors[0].connected = false;
    io.device.connectors[0].modes.clear();
    io.pending_hotplug = 1;
  }
  void replug() {
    io.device = bochs_like_device();
    io.pending_hotplug = 1;
  }
};

TEST(KmsPresenter, FirstFrameGoesOnScreenByAModeset) {
  Rig r;
  r.frames(1);
  EXPECT_EQ(r.io.modesets, 1);
  EXPECT_EQ(r.io.flips, 0);
  EXPECT_EQ(r.presenter.state(), OutputState::kActive);
  EXPECT_TRUE(r.presenter.stats().on_screen);
  EXPECT_EQ(r.presenter.stats().first_flip_ns, 1'000'000'000);
  EXPECT_EQ(r.io.last_modeset.connector_name, "Virtual-1");
  EXPECT_EQ(r.io.last_modeset.mode.refresh_hz, 75);
}

TEST(KmsPresenter, LaterFramesFlipAndReleaseWhatTheFlipReplaced) {
  Rig r;
  r.frames(100);
  const KmsStats& s = r.presenter.stats();
  EXPECT_EQ(s.frames_presented, 100u);
  EXPECT_EQ(r.io.flips, 99);
  EXPECT_EQ(s.flips_completed, 99u);  // the 100th is still pending: one modeset + 98 + ...
  EXPECT_EQ(s.flips_missed, 0u);
  EXPECT_EQ(r.io.locks, 100);
  EXPECT_LE(r.io.max_locked, 2);  // one on screen, one pending: double buffering
  EXPECT_EQ(r.io.locked_count(), 2);
}

TEST(KmsPresenter, AFlipStillPendingDropsTheNewFrameAndCountsIt) {
  Rig r;
  r.frames(3);
  r.io.flips_complete = false;  // the display stopped completing flips (slow vblank)
  r.frames(5);
  const KmsStats& s = r.presenter.stats();
  EXPECT_EQ(s.flips_missed, 5u);      // frame 3's flip is still queued: frames 4..8 dropped
  EXPECT_EQ(r.io.locked_count(), 2);  // dropped frames were released, never queued
  r.io.flips_complete = true;
  r.frames(2);
  EXPECT_EQ(r.presenter.stats().flips_missed, 5u);
  EXPECT_LE(r.io.max_locked, 3);  // a dropped frame's buffer, released at once
}

TEST(KmsPresenter, KernelBusyIsAMissedFlipNotAnError) {
  Rig r;
  r.frames(2);
  r.io.next_flip_result = -EBUSY;
  r.frames(3);
  EXPECT_EQ(r.presenter.stats().flips_missed, 3u);
  EXPECT_EQ(r.presenter.state(), OutputState::kActive);
  EXPECT_EQ(r.presenter.stats().outages, 0u);
}

TEST(KmsPresenter, UnplugIsAnOutageCountedOnceAndFramesAreDropped) {
  Rig r;
  r.frames(10);
  r.unplug();
  r.frames(30);
  const KmsStats& s = r.presenter.stats();
  EXPECT_EQ(r.presenter.state(), OutputState::kOutage);
  EXPECT_EQ(r.presenter.outage_cause(), OutageCause::kDisconnected);
  EXPECT_EQ(s.outages, 1u);
  EXPECT_EQ(s.frames_dropped_outage, 30u);
  EXPECT_FALSE(s.on_screen);
  EXPECT_EQ(r.io.flips, 9);   // no flip was asked for while unplugged
  EXPECT_EQ(r.io.swaps, 40);  // but every frame was still swapped (the loop keeps its period)
  EXPECT_EQ(s.hotplug_events, 1u);
  EXPECT_NE(r.presenter.last_problem().find("Virtual-1: connector disconnected"), std::string::npos);
}

TEST(KmsPresenter, ReplugRerunsTheModesetAndCountsTheOutageTime) {
  Rig r;
  r.frames(10);
  r.unplug();
  r.frames(30);
  r.replug();
  r.frames(10);
  const KmsStats& s = r.presenter.stats();
  EXPECT_EQ(r.presenter.state(), OutputState::kActive);
  EXPECT_EQ(r.io.modesets, 2);
  EXPECT_EQ(s.modesets, 2u);
  EXPECT_EQ(s.outages, 1u);
  EXPECT_EQ(s.outage_ns, 30LL * 33'333'333);
  EXPECT_TRUE(s.on_screen);
  EXPECT_EQ(s.hotplug_events, 2u);
  EXPECT_LE(r.io.max_locked, 2);
}

// hal::Display's generic counters (the report's display section, READY=1's condition).
TEST(KmsPresenter, DisplayStatsCountShownFramesMissedFlipsAndOutagesSoFar) {
  Rig r;
  EXPECT_EQ(r.presenter.display_stats().first_shown_ns, -1);  // nothing shown yet: no READY
  r.frames(5);
  r.io.next_flip_result = -EBUSY;
  r.frames(1);
  r.io.next_flip_result = 0;
  r.unplug();
  r.frames(4);
  DisplayStats d = r.presenter.display_stats();
  EXPECT_EQ(d.frames_presented, 10u);
  EXPECT_EQ(d.frames_shown, 5u);  // the modeset and four completed flips (frame 6's was refused)
  EXPECT_EQ(d.flips_missed, 1u);
  EXPECT_EQ(d.frames_dropped_outage, 4u);
  EXPECT_EQ(d.outages, 1u);
  EXPECT_EQ(d.outage_ns, 4LL * 33'333'333);  // still going on: counted up to now
  EXPECT_EQ(d.first_shown_ns, 1'000'000'000);
  EXPECT_FALSE(d.on_screen);
  r.replug();
  r.frames(3);
  r.io.clock_ns += 1'000'000'000;
  d = r.presenter.display_stats();
  EXPECT_EQ(d.outage_ns, 4LL * 33'333'333);  // over: no longer grows
  EXPECT_TRUE(d.on_screen);
  EXPECT_EQ(d.frames_shown, 7u);  // the replug's modeset and one flip; the last is pending
}

// A first frame that cannot be shown is not an error: nothing is on screen (READY=1 waits)
// until the retried modeset succeeds.
TEST(KmsPresenter, NothingIsShownUntilAFailedFirstModesetIsRetried) {
  Rig r;
  r.io.next_modeset_result = -EACCES;  // another process holds the master at boot
  r.frames(3);
  EXPECT_EQ(r.presenter.display_stats().first_shown_ns, -1);
  EXPECT_EQ(r.presenter.display_stats().frames_shown, 0u);
  r.io.next_modeset_result = 0;
  r.frames(17);  // the next master retry (at most 500 ms later), then the modeset
  const DisplayStats d = r.presenter.display_stats();
  EXPECT_GT(d.first_shown_ns, 1'000'000'000);
  EXPECT_TRUE(d.on_screen);
  EXPECT_EQ(d.outages, 1u);
}

TEST(KmsPresenter, UnplugAndReplugSeenInOneDrainStillModesets) {
  Rig r;
  r.frames(5);
  r.io.pending_hotplug = 2;  // both events arrived between two frames; the probe sees connected
  r.frames(2);
  EXPECT_EQ(r.io.modesets, 2);
  EXPECT_EQ(r.presenter.state(), OutputState::kActive);
}

TEST(KmsPresenter, HotplugOfAnotherConnectorLeavesOursAlone) {
  Rig r;
  r.frames(5);
  r.io.device.connectors[1].connected = true;
  r.io.device.connectors[1].modes = {{1920, 1080, 60, true, 0}};
  r.io.pending_hotplug = 1;
  r.frames(5);
  EXPECT_EQ(r.io.modesets, 1);
  EXPECT_EQ(r.presenter.stats().outages, 0u);
}

TEST(KmsPresenter, ReplugWithoutTheSurfacesSizeStaysInOutageAndSaysWhy) {
  Rig r;
  r.frames(3);
  r.unplug();
  r.frames(3);
  r.io.device = bochs_like_device();
  r.io.device.connectors[0].modes = {{1920, 1080, 60, true, 0}};  // another projector
  r.io.pending_hotplug = 1;
  r.frames(3);
  EXPECT_EQ(r.presenter.state(), OutputState::kOutage);
  EXPECT_EQ(r.presenter.outage_cause(), OutageCause::kNoMode);
  EXPECT_EQ(r.presenter.stats().outages, 1u);
  EXPECT_NE(r.presenter.last_problem().find("no mode 1280x800 (modes: 1920x1080@60*)"), std::string::npos);
}

TEST(KmsPresenter, LostMasterIsSurvivedBySetMasterRetries) {
  Rig r;
  r.frames(5);
  r.io.next_flip_result = -EACCES;  // a VT switch or another process took the card
  r.io.set_master_result = -EACCES;
  r.frames(1);
  EXPECT_EQ(r.presenter.outage_cause(), OutageCause::kMasterLost);
  r.io.next_flip_result = 0;
  r.frames(40);  // 33.3 ms apart: a retry at once, then every 500 ms (outage frames 1, 17, 33)
  EXPECT_EQ(r.io.master_calls, 3);
  EXPECT_EQ(r.presenter.state(), OutputState::kOutage);
  r.io.set_master_result = 0;
  r.frames(17);  // the next retry (outage frame 49) succeeds, the frame after modesets
  EXPECT_EQ(r.presenter.state(), OutputState::kActive);
  EXPECT_EQ(r.io.modesets, 2);
  EXPECT_EQ(r.presenter.stats().outages, 1u);
  EXPECT_GT(r.presenter.stats().outage_ns, 0);
}

TEST(KmsPresenter, FailedFirstModesetIsAnOutageNotACrash) {
  Rig r;
  r.io.next_modeset_result = -EINVAL;
  r.frames(2);  // frame 1 fails its modeset; frame 2 is dropped and schedules a retry
  EXPECT_EQ(r.presenter.state(), OutputState::kNeedModeset);
  EXPECT_EQ(r.presenter.outage_cause(), OutageCause::kFlipFailed);
  EXPECT_EQ(r.presenter.stats().first_flip_ns, -1);
  EXPECT_FALSE(r.presenter.stats().on_screen);
  EXPECT_NE(r.presenter.last_problem().find("Invalid argument"), std::string::npos);
  EXPECT_EQ(r.io.locked_count(), 0);
  r.io.next_modeset_result = 0;
  r.replug();
  r.frames(1);
  EXPECT_EQ(r.presenter.state(), OutputState::kActive);
}

TEST(KmsPresenter, AFailedFlipIsRetriedByAModesetEvery500Ms) {
  Rig r;
  r.frames(3);
  r.io.next_flip_result = -EINVAL;
  r.io.next_modeset_result = -EINVAL;
  r.frames(1);
  EXPECT_EQ(r.presenter.outage_cause(), OutageCause::kFlipFailed);
  r.frames(20);  // retries at outage frames 1 and 17, each a failed modeset
  EXPECT_EQ(r.io.modesets, 3);
  EXPECT_EQ(r.presenter.stats().outages, 1u);  // still the one outage
  r.io.next_flip_result = 0;
  r.io.next_modeset_result = 0;
  r.frames(17);
  EXPECT_EQ(r.presenter.state(), OutputState::kActive);
  EXPECT_EQ(r.io.modesets, 4);
  EXPECT_EQ(r.presenter.stats().outages, 1u);
}

TEST(KmsPresenter, SettleCompletesThePendingFlip) {
  Rig r;
  r.frames(4);
  r.presenter.settle();
  EXPECT_EQ(r.presenter.stats().flips_completed, 4u);
  EXPECT_EQ(r.io.locked_count(), 1);
  EXPECT_EQ(r.presenter.on_screen().fb_id, r.io.last_flip_fb);
}

}  // namespace
}  // namespace kiosk::hal::kms
