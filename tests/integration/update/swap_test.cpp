// ContentSwap on real slots: installed content is loaded off the tick thread and taken with one
// exchange; a health check marks it good; a loader failure or a failed health check rolls back
// and brings the previous slot's content back the same way.
#include <chrono>
#include <thread>

#include "firmware/update/content_swap.hpp"
#include "update/content_check.hpp"
#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

struct FakeContent {
  fs::path dir;
  ContentFacts facts;
};

class Swap : public UpdateFixture {
 protected:
  template <class Pred>
  bool wait_for(Pred done) {
    for (int i = 0; i < 200; ++i) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  std::unique_ptr<FakeContent> take(ContentSwap<FakeContent>& swap) {
    std::unique_ptr<FakeContent> got;
    wait_for([&] { return (got = swap.take_ready()) != nullptr; });
    return got;
  }

  std::atomic<bool> fail_loads_{false};
  std::vector<std::string> reports_;
  std::mutex reports_mutex_;

  ContentSwap<FakeContent>::Loader loader() {
    return [this](const ContentChoice& choice) -> Result<std::unique_ptr<FakeContent>> {
      const fs::path& dir = choice.dir;
      if (fail_loads_) return make_error(dir.string() + ": frames did not render");
      auto facts = check_content_dir(dir);
      if (!facts) return facts.error();
      return std::make_unique<FakeContent>(FakeContent{dir, *facts});
    };
  }
  ContentSwap<FakeContent>::Reporter reporter() {
    return [this](const std::string& line) {
      std::lock_guard lock(reports_mutex_);
      reports_.push_back(line);
    };
  }
};

TEST_F(Swap, LoadsOffTheTickThreadThenMarksGoodOnHealth) {
  ContentSwap<FakeContent> swap(config_, loader(), reporter());
  EXPECT_EQ(swap.take_ready(), nullptr);
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 1}), "test"));
  swap.offer();
  auto content = take(swap);
  ASSERT_NE(content, nullptr);
  EXPECT_EQ(content->dir, config_.slot_dir(Slot::a));
  EXPECT_GT(content->facts.routes_planned, 0u);
  EXPECT_EQ(state().boot_attempts, 1u);  // the swap counted as a run on trial content
  swap.retire(std::move(content));
  swap.confirm_healthy();
  EXPECT_TRUE(wait_for([&] { return !state().trial; }));
  EXPECT_EQ(state().last.outcome, Outcome::marked_good);
}

TEST_F(Swap, AContentThatFailsToLoadRollsBackAndThePreviousComesBack) {
  ContentSwap<FakeContent> swap(config_, loader(), reporter());
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 1}), "test"));
  ASSERT_TRUE(mark_good(config_));
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 2}), "test"));
  fail_loads_ = true;
  swap.offer();
  ASSERT_TRUE(wait_for([&] { return state().active_version == 1 && !swap.busy(); }));
  EXPECT_EQ(state().last.outcome, Outcome::rolled_back);
  EXPECT_NE(state().last.message.find("frames did not render"), std::string::npos) << state().last.message;
  fail_loads_ = false;
  auto content = take(swap);  // the previous slot, offered again after the rollback
  ASSERT_NE(content, nullptr);
  EXPECT_EQ(content->dir, config_.slot_dir(Slot::a));
}

TEST_F(Swap, AFailedHealthCheckRollsBack) {
  ContentSwap<FakeContent> swap(config_, loader(), reporter());
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 1}), "test"));
  ASSERT_TRUE(mark_good(config_));
  ASSERT_TRUE(install_bundle(config_, bundle({.version = 2}), "test"));
  swap.offer();
  auto v2 = take(swap);
  ASSERT_NE(v2, nullptr);
  EXPECT_EQ(v2->dir, config_.slot_dir(Slot::b));
  swap.report_unhealthy("a route did not plan on the box");
  auto v1 = take(swap);
  ASSERT_NE(v1, nullptr);
  EXPECT_EQ(v1->dir, config_.slot_dir(Slot::a));
  EXPECT_EQ(state().active_version, 1u);
  EXPECT_NE(state().last.message.find("a route did not plan"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::update::testing
