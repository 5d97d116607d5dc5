// The graph search on the default content: paths follow the graph (jumps apart unless a run
// ends) and the landmark bounds keep them optimal.
#include <gtest/gtest.h>

#include "planner/graph_search.hpp"
#include "planner_fixtures.hpp"

namespace kiosk::planner {
namespace {

using testing::default_content;
using testing::route_to;
using testing_support::kVisitor;
using testing_support::make_player;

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

}  // namespace
}  // namespace kiosk::planner
