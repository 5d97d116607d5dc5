// The guide player on the default content: the full method's fingertip on the route, the wall,
// bad input, the behaviour states (play_state), and no heap allocation while it plays.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "default_content.hpp"
#include "firmware/loop/alloc_counter.hpp"
#include "planner_fixtures.hpp"
#include "planner/guide_player.hpp"

namespace kiosk::planner {
namespace {

namespace alloc_counter = firmware::alloc_counter;
using testing::default_content;
using testing::route_to;
using testing_support::kVisitor;
using testing_support::make_player;

TEST(GuidePlayer, FullMethodKeepsTheFingertipOnTheRouteAndOutOfTheWall) {
  auto player = make_player(Variant::kFull);
  int traced = 0, on_route = 0;
  for (std::uint32_t dest = 0; dest < 6; ++dest) {
    auto legs = route_to(dest);
    ASSERT_FALSE(legs.empty());
    ASSERT_TRUE(player->start_route(legs, kVisitor));
    for (int tick = 0; tick < 60 * 30 && player->explaining(); ++tick) {
      player->plan_ahead();
      player->tick(kVisitor);
      const TickOutput& out = player->output();
      for (const auto& p : out.model_positions_m) ASSERT_GE(p.z(), -0.001f) << "behind the wall";
      if (out.phase != Phase::kTrace) continue;
      Eigen::Vector3f tip = out.fingertip_world_m;
      tip.y() -= default_content().motion.board().lower_edge_m;
      ++traced;
      if (legs[out.leg].distance(tip) < 0.015f) ++on_route;
    }
    EXPECT_FALSE(player->explaining()) << "the explanation ends";
  }
  ASSERT_GT(traced, 100);
  EXPECT_GT(on_route, traced * 9 / 10) << on_route << " of " << traced << " trace ticks within 15 mm";
}

TEST(GuidePlayer, IkOnlyStaysWhereItStands) {
  auto player = make_player(Variant::kIkOnly);
  ASSERT_TRUE(player->start_route(route_to(3), kVisitor));
  player->tick(kVisitor);
  player->tick(kVisitor);
  Eigen::Vector3f start = player->output().root_position_m;
  while (player->explaining()) {
    player->plan_ahead();
    player->tick(kVisitor);
    EXPECT_LT((player->output().root_position_m - start).norm(), 1e-4f);
  }
}

// The boot defers the route tables past the first frame: the guide idles without them, a route
// is refused until prepare_routes(), and then it plays as one made with them.
TEST(GuidePlayer, DeferredRouteTablesIdleFirstAndRouteAfterPrepare) {
  PlayerSettings settings;
  settings.defer_route_tables = true;
  auto player = GuidePlayer::create(default_content().motion, settings).value();
  EXPECT_FALSE(player->routes_ready());
  for (int tick = 0; tick < 30; ++tick) {
    player->plan_ahead();
    player->tick(kVisitor);
  }
  EXPECT_FALSE(player->explaining());
  EXPECT_TRUE(player->output().fingertip_world_m.allFinite());
  const Status refused = player->start_route(route_to(2), kVisitor);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("prepare_routes"), std::string::npos) << refused.error().message;
  player->prepare_routes();
  player->prepare_routes();  // once is enough: the second call changes nothing
  ASSERT_TRUE(player->routes_ready());
  ASSERT_TRUE(player->start_route(route_to(2), kVisitor));
  int ticks = 0;
  for (; ticks < 60 * 30 && player->explaining(); ++ticks) {
    player->plan_ahead();
    player->tick(kVisitor);
  }
  EXPECT_FALSE(player->explaining()) << "the explanation ends";
  EXPECT_GT(player->planned_legs(), 0u);
}

TEST(GuidePlayer, RefusesAnEmptyRouteAndANonFiniteVisitor) {
  auto player = make_player(Variant::kFull);
  EXPECT_FALSE(player->start_route({}, kVisitor));
  EXPECT_FALSE(player->start_route(route_to(1), Eigen::Vector3f(NAN, 0, 1)));
  // A visitor lost mid-route keeps the last position.
  ASSERT_TRUE(player->start_route(route_to(1), kVisitor));
  for (int i = 0; i < 30; ++i) player->tick(Eigen::Vector3f(NAN, NAN, NAN));
  EXPECT_TRUE(player->output().fingertip_world_m.allFinite());
}

TEST(GuidePlayer, NoHeapAllocationOverAThousandTicks) {
  auto player = make_player(Variant::kFull);
  auto legs_a = route_to(2), legs_b = route_to(5);
  ASSERT_TRUE(player->start_route(legs_a, kVisitor));  // warm: first use of every buffer
  for (int i = 0; i < 200; ++i) {
    player->plan_ahead();
    player->tick(kVisitor);
  }
  const auto before = alloc_counter::count();
  alloc_counter::count_all_threads(true);  // every heap allocation of the process
  for (int i = 0; i < 1000; ++i) {
    if (!player->explaining()) (void)player->start_route(i % 2 ? legs_a : legs_b, kVisitor);
    player->plan_ahead();
    player->tick(kVisitor);
  }
  alloc_counter::count_all_threads(false);
  EXPECT_EQ(alloc_counter::count() - before, 0u);
}

// Ticks until the state playing is `name`; how many ticks that took (or `limit`).
int ticks_until_state(GuidePlayer& player, std::string_view name, int limit) {
  int ticks = 0;
  for (; ticks < limit && player.current_state() != name; ++ticks) {
    player.plan_ahead();
    player.tick(kVisitor);
  }
  return ticks;
}

TEST(GuidePlayerStates, GreetIsPlayedFromTheStartOfATakeWithinASecond) {
  const auto& db = default_content().motion;
  auto player = make_player(Variant::kFull);
  EXPECT_EQ(ticks_until_state(*player, "idle", 30), 0) << "idle by default";
  for (int i = 0; i < 45; ++i) player->tick(kVisitor);
  ASSERT_TRUE(player->play_state("greet"));
  EXPECT_EQ(player->set_state(), "greet");
  ASSERT_LT(ticks_until_state(*player, "greet", 30), 30) << "greet within a second";
  std::uint32_t first = player->output().frame;
  EXPECT_TRUE(first == 0 || db.next_frame(first - 1) != first ||
              db.frame_states()[first - 1] != db.frame_states()[first])
      << "frame " << first << " is not the first of a run";
  for (int i = 0; i < 90; ++i) {
    player->tick(kVisitor);
    EXPECT_EQ(player->current_state(), "greet");
    EXPECT_TRUE(player->output().fingertip_world_m.allFinite());
  }
}

TEST(GuidePlayerStates, EveryBehaviourStateIsEnteredWithinASecond) {
  auto player = make_player(Variant::kFull);
  for (const char* name : {"listen", "farewell", "greet", "idle"}) {
    ASSERT_TRUE(player->play_state(name)) << name;
    EXPECT_LT(ticks_until_state(*player, name, 30), 30) << name;
  }
}

TEST(GuidePlayerStates, AnUnknownStateIsAnErrorNamingItAndChangesNothing) {
  const auto& db = default_content().motion;
  auto player = make_player(Variant::kFull);
  ASSERT_TRUE(player->play_state("listen"));
  ticks_until_state(*player, "listen", 30);
  Status s = player->play_state("moonwalk");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("moonwalk"), std::string::npos) << s.error().message;
  EXPECT_EQ(player->set_state(), "listen");
  for (int i = 0; i < 30; ++i) player->tick(kVisitor);
  EXPECT_EQ(player->current_state(), "listen");
  for (std::uint32_t i = 0; i < db.state_count(); ++i)
    if (db.state(i).graph_frames.empty()) {
      EXPECT_FALSE(player->play_state(db.state(i).name)) << db.state(i).name;
    }
}

TEST(GuidePlayerStates, ARouteAfterGreetPlaysAndEndsInTheStateLastSet) {
  auto player = make_player(Variant::kFull);
  ASSERT_TRUE(player->play_state("greet"));
  ticks_until_state(*player, "greet", 30);
  auto legs = route_to(3);
  ASSERT_TRUE(player->start_route(legs, kVisitor));
  int traced = 0, on_route = 0;
  for (int tick = 0; tick < 60 * 30 && player->explaining(); ++tick) {
    player->plan_ahead();
    player->tick(kVisitor);
    if (tick == 100) {
      ASSERT_TRUE(player->play_state("listen"));  // while explaining: for afterwards
    }
    const TickOutput& out = player->output();
    if (out.phase != Phase::kTrace) continue;
    Eigen::Vector3f tip = out.fingertip_world_m;
    tip.y() -= default_content().motion.board().lower_edge_m;
    ++traced;
    if (legs[out.leg].distance(tip) < 0.015f) ++on_route;
  }
  EXPECT_FALSE(player->explaining());
  ASSERT_GT(traced, 10);
  EXPECT_GT(on_route, traced * 9 / 10);
  // Once the hand has left the board (it finishes what it was pointing at).
  EXPECT_LT(ticks_until_state(*player, "listen", 150), 150) << "back to the state last set";
  ASSERT_TRUE(player->play_state("farewell"));
  ASSERT_TRUE(player->start_route(legs, kVisitor));
  player->stop_route();
  EXPECT_LT(ticks_until_state(*player, "farewell", 150), 150) << "a dropped route too";
}

TEST(GuidePlayerStates, NoHeapAllocationWhileStatesChange) {
  auto player = make_player(Variant::kFull);
  auto legs = route_to(4);
  const char* states[] = {"greet", "listen", "farewell", "idle"};
  ASSERT_TRUE(player->start_route(legs, kVisitor));  // warm
  for (int i = 0; i < 200; ++i) {
    player->plan_ahead();
    player->tick(kVisitor);
  }
  const auto before = alloc_counter::count();
  alloc_counter::count_all_threads(true);  // every heap allocation of the process
  for (int i = 0; i < 1500; ++i) {
    if (i % 150 == 0) (void)player->play_state(states[(i / 150) % 4]);
    if (i % 500 == 250 && !player->explaining()) (void)player->start_route(legs, kVisitor);
    player->plan_ahead();
    player->tick(kVisitor);
    (void)player->current_state();
  }
  alloc_counter::count_all_threads(false);
  EXPECT_EQ(alloc_counter::count() - before, 0u);
}

}  // namespace
}  // namespace kiosk::planner
