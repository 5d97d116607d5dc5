// The planner on the default content: eq. (1), the graph search's paths, the full method's
// fingertip on the route, the wall, bad input, the behaviour states (play_state), and no heap
// allocation while it plays.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <string_view>

#include "default_content.hpp"
#include "planner/graph_search.hpp"
#include "planner/guide_player.hpp"
#include "planner/nearest_pose.hpp"
#include "planner/pose_query.hpp"

// Counts every heap allocation of the process while `counting` is set. (GCC cannot see that the
// replaced new and delete below are a matching pair.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace kiosk::planner {
namespace {

using testing::default_content;
using testing::route_to;

const Eigen::Vector3f kVisitor(0.6f, 0.0f, 1.5f);

std::unique_ptr<GuidePlayer> make_player(Variant variant) {
  PlayerSettings settings;
  settings.variant = variant;
  return GuidePlayer::create(default_content().motion, settings).value();
}

TEST(PoseQuery, FindsTheCheapestContactFrame) {
  const auto& db = default_content().motion;
  PoseQuery query(db);
  ASSERT_FALSE(query.empty());
  EXPECT_TRUE(query.contact_only());
  Eigen::Vector3f point(0.3f, 0.5f, 0.0f);
  std::uint32_t best = query.find(point, kVisitor);
  for (std::uint32_t f : query.candidates()) EXPECT_LE(query.cost(best, point, kVisitor), query.cost(f, point, kVisitor));
  EXPECT_LT((motion::to_eigen(db.fingertip_board_m()[best]) - point).norm(), 0.08f);
}

// find() visits only the cells near the point: it must pick what a scan of every candidate
// picks (the lowest frame of equal cost), for points on, beside and far off the board, visitors
// near and far, and weights that make either term matter most.
TEST(PoseQuery, PicksWhatAScanOfEveryCandidatePicks) {
  const auto& db = default_content().motion;
  for (PoseQueryWeights weights : {PoseQueryWeights{}, PoseQueryWeights{1.0f, 2.0f}, PoseQueryWeights{0.0f, 1.0f}}) {
    PoseQuery query(db, weights);
    std::uint64_t rng = 12345;
    auto uniform = [&](float lo, float hi) {
      rng = rng * 6364136223846793005ull + 1442695040888963407ull;
      return lo + (hi - lo) * static_cast<float>(rng >> 40) / static_cast<float>(1ull << 24);
    };
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::Vector3f point(uniform(-0.5f, 2.0f), uniform(-0.5f, 1.5f), trial % 5 == 0 ? uniform(0.0f, 0.3f) : 0.0f);
      Eigen::Vector3f visitor(uniform(-1.0f, 2.0f), 0.0f, uniform(0.3f, 4.0f));
      std::uint32_t scan = query.candidates().front();
      for (std::uint32_t f : query.candidates())
        if (query.cost(f, point, visitor) < query.cost(scan, point, visitor)) scan = f;
      ASSERT_EQ(query.find(point, visitor), scan) << "point " << point.transpose() << " visitor " << visitor.transpose()
                                                  << " alpha " << weights.alpha << " beta " << weights.beta;
    }
  }
}

// NearestPose searches outward by the root's x: it must pick what a scan of the whole set
// picks (the lowest frame of equal distance), from frames of every state.
TEST(NearestPose, PicksWhatAScanOfTheSetPicks) {
  const auto& db = default_content().motion;
  auto explain = db.explain_state()->graph_frames;
  NearestPose nearest(db, explain);
  for (std::uint32_t trial = 0; trial < 300; ++trial) {
    std::uint32_t frame = (trial * 7919u) % db.frame_count();
    std::uint32_t scan = explain.front();
    for (std::uint32_t f : explain)
      if (NearestPose::distance(db, frame, f) < NearestPose::distance(db, frame, scan)) scan = f;
    ASSERT_EQ(nearest.find(frame), scan) << "from frame " << frame;
  }
  EXPECT_EQ(NearestPose().find(3), 0u);
}

TEST(GraphSearch, PathsFollowTheGraphWithJumpsApartUnlessARunEnds) {
  const auto& db = default_content().motion;
  GraphSearch search(db);
  auto frames = db.explain_state()->graph_frames;
  std::vector<std::uint32_t> path;
  BoardSegment segment{{0.3f, 0.4f}, {0.8f, 0.7f}};
  for (int trial = 0; trial < 20; ++trial) {
    std::uint32_t from = frames[(trial * 7919) % frames.size()], to = frames[(trial * 104729 + 13) % frames.size()];
    // Odd trials trace a segment: that search runs from both ends.
    ASSERT_TRUE(search.search(from, to, trial % 2 ? &segment : nullptr, 100000, path)) << from << " -> " << to;
    ASSERT_EQ(path.front(), from);
    ASSERT_EQ(path.back(), to);
    int since_jump = 1000;
    for (std::size_t i = 1; i < path.size(); ++i) {
      bool natural = db.next_frame(path[i - 1]) == path[i];
      bool jump = false;
      for (const auto& t : db.transitions(path[i - 1])) jump = jump || t.to_frame == path[i];
      ASSERT_TRUE(natural || jump) << "step " << path[i - 1] << " -> " << path[i] << " is not an edge";
      if (!natural) {
        // Only the end of a captured run (no next frame) may force an earlier jump.
        bool run_ended = !db.next_frame(path[i - 1]).has_value();
        EXPECT_TRUE(since_jump >= SearchCosts{}.min_frames_after_jump || run_ended) << "jumps too close";
        since_jump = 0;
      }
      ++since_jump;
    }
  }
}

// A* with the landmarks' bounds, and the trace search from both ends, find paths as cheap as
// plain Dijkstra, with and without a segment's stray cost.
TEST(GraphSearch, LandmarkBoundsKeepThePathsOptimal) {
  const auto& db = default_content().motion;
  GraphSearch fast(db);
  SearchCosts plain_costs;
  plain_costs.use_landmarks = false;
  plain_costs.both_ways = false;
  GraphSearch plain(db, plain_costs);
  auto frames = db.explain_state()->graph_frames;
  BoardSegment segment{{0.4f, 0.6f}, {0.9f, 0.5f}};
  std::vector<std::uint32_t> path;
  for (int trial = 0; trial < 30; ++trial) {
    std::uint32_t from = frames[(trial * 6007 + 5) % frames.size()], to = frames[(trial * 7451 + 101) % frames.size()];
    const BoardSegment* seg = trial % 2 ? &segment : nullptr;
    ASSERT_TRUE(plain.search(from, to, seg, 100000, path));
    ASSERT_TRUE(fast.search(from, to, seg, 100000, path));
    EXPECT_NEAR(fast.last_cost(), plain.last_cost(), 1e-3f * plain.last_cost()) << from << " -> " << to;
  }
}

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
  allocations = 0;
  counting = true;
  for (int i = 0; i < 1000; ++i) {
    if (!player->explaining()) (void)player->start_route(i % 2 ? legs_a : legs_b, kVisitor);
    player->plan_ahead();
    player->tick(kVisitor);
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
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
  EXPECT_TRUE(first == 0 || db.next_frame(first - 1) != first || db.frame_states()[first - 1] != db.frame_states()[first])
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
  allocations = 0;
  counting = true;
  for (int i = 0; i < 1500; ++i) {
    if (i % 150 == 0) (void)player->play_state(states[(i / 150) % 4]);
    if (i % 500 == 250 && !player->explaining()) (void)player->start_route(legs, kVisitor);
    player->plan_ahead();
    player->tick(kVisitor);
    (void)player->current_state();
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

}  // namespace
}  // namespace kiosk::planner
