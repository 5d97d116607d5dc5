// Equation (1) on the default content: the pose query picks the cheapest frame, as a scan of
// every candidate would; the nearest-pose search picks what a scan of the set picks.
#include <gtest/gtest.h>

#include "planner/nearest_pose.hpp"
#include "planner/pose_query.hpp"
#include "planner_fixtures.hpp"

namespace kiosk::planner {
namespace {

using testing::default_content;
using testing::route_to;
using testing_support::kVisitor;
using testing_support::make_player;

TEST(PoseQuery, FindsTheCheapestContactFrame) {
  const auto& db = default_content().motion;
  PoseQuery query(db);
  ASSERT_FALSE(query.empty());
  EXPECT_TRUE(query.contact_only());
  Eigen::Vector3f point(0.3f, 0.5f, 0.0f);
  std::uint32_t best = query.find(point, kVisitor);
  for (std::uint32_t f : query.candidates())
    EXPECT_LE(query.cost(best, point, kVisitor), query.cost(f, point, kVisitor));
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

}  // namespace
}  // namespace kiosk::planner
