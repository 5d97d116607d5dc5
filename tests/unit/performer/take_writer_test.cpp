// What the performer writes re-reads through the project's importers to the same poses.
#include <gtest/gtest.h>

#include <filesystem>

#include "capture/bvh.hpp"
#include "performer/body.hpp"
#include "performer/script.hpp"
#include "performer/session.hpp"
#include "performer/take_writer.hpp"

namespace kiosk::performer {
namespace {

TEST(TakeWriter, BvhRoundTripKeepsEveryJointPositionWithinAMillimetre) {
  const Body body = make_body(1.70);
  const Skeleton skeleton = make_skeleton(body);
  const TakePlan plan = plan_take(body, BoardGeometry{}, {"t", 1, 12.0, 9});
  const Clip clip = render_clip(body, skeleton, plan, 30, session_board_pose());
  capture::BvhWriteOptions w;
  w.units_per_metre = 100;
  w.decimals = 5;
  capture::BvhReadOptions r;
  r.scale = 0.01;
  auto back = capture::parse_bvh(capture::format_bvh(clip, w), "t.bvh", r);
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->clip.frame_count(), clip.frame_count());
  ASSERT_EQ(back->clip.skeleton.names, clip.skeleton.names);
  const int n = skeleton.joint_count();
  std::vector<Eigen::Vector3f> pa(n), pb(n);
  std::vector<Eigen::Quaternionf> ra(n), rb(n);
  double worst = 0;
  int worst_joint = -1, worst_frame = -1;
  for (int f = 0; f < clip.frame_count(); ++f) {
    local_to_model(clip.skeleton, clip.pose(f), pa, ra);
    local_to_model(back->clip.skeleton, back->clip.pose(f), pb, rb);
    for (int j = 0; j < n; ++j) {
      const double e = (pa[j] - pb[j]).norm();
      if (e > worst) worst = e, worst_joint = j, worst_frame = f;
    }
  }
  EXPECT_LT(worst, 1e-3) << "joint " << worst_joint << " frame " << worst_frame;
}

}  // namespace
}  // namespace kiosk::performer
