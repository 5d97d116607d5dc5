// A compiled character plays a route of the default content: the planner's pose retargeted onto
// it every tick without allocation, and its fingertip on the route as closely as the capture's
// own (within + 2 mm) whatever its proportions: the default guide, a 1.45 m and a 1.95 m one
// (other arm lengths), the VRM 0.x flavour, and the real CC0 character when present.
#include <gtest/gtest.h>

#include <filesystem>

#include "character/retarget.hpp"
#include "character_fixture.hpp"
#include "default_content.hpp"
#include "firmware/loop/alloc_counter.hpp"
#include "planner/guide_player.hpp"
#include "planner_fixtures.hpp"

namespace kiosk {
namespace {

namespace alloc_counter = firmware::alloc_counter;
using kiosk::testing::default_content;
using kiosk::testing::route_to;
using planner::testing_support::kVisitor;

struct RouteScore {
  int traced = 0;
  double capture_mm = 0, character_mm = 0, fit_mm = 0;  // mean distances
  double max_fit_mm = 0;
  std::size_t allocations = 0;
};

RouteScore play(const character::CharacterView& view) {
  const auto& db = default_content().motion;
  auto r = character::Retargeter::create(view, db.skeleton(), db.fingertip_joint());
  EXPECT_TRUE(r) << (r ? "" : r.error().message);
  if (!r) return {};
  std::vector<Eigen::Vector3f> pos(static_cast<std::size_t>(r->joint_count()));
  std::vector<Eigen::Quaternionf> rot(pos.size());
  character::RetargetOutput out;
  out.positions_world = pos;
  out.rotations_world = rot;
  auto player = planner::testing_support::make_player(planner::Variant::kFull);
  RouteScore score;
  const float lower_edge = db.board().lower_edge_m;
  for (std::uint32_t dest = 0; dest < 3; ++dest) {
    const auto legs = route_to(dest);
    EXPECT_TRUE(player->start_route(legs, kVisitor));
    for (int tick = 0; tick < 60 * 30 && player->explaining(); ++tick) {
      player->plan_ahead();
      player->tick(kVisitor);
      const auto& t = player->output();
      character::RetargetInput in{t.model_positions_m, t.model_rotations, &t.gaze_target_world_m, true};
      const auto before = alloc_counter::count();
      r->run(in, out);
      score.allocations += alloc_counter::count() - before;
      if (t.phase != planner::Phase::kTrace) continue;
      auto on_board = [&](Eigen::Vector3f p) {
        p.y() -= lower_edge;
        return legs[static_cast<std::size_t>(t.leg)].distance(p);
      };
      ++score.traced;
      score.capture_mm += on_board(t.fingertip_world_m) * 1e3;
      score.character_mm += on_board(out.fingertip_world) * 1e3;
      score.fit_mm += out.fingertip_error_m * 1e3;
      score.max_fit_mm = std::max(score.max_fit_mm, static_cast<double>(out.fingertip_error_m) * 1e3);
      for (const auto& p : pos) EXPECT_TRUE(p.allFinite());
    }
  }
  if (score.traced > 0) {
    score.capture_mm /= score.traced;
    score.character_mm /= score.traced;
    score.fit_mm /= score.traced;
  }
  return score;
}

void expect_on_route(const std::string& what, const RouteScore& s) {
  std::printf(
      "%s: %d trace ticks, fingertip to the leg: capture %.2f mm, character %.2f mm; "
      "character to the capture's fingertip mean %.2f max %.2f mm\n",
      what.c_str(), s.traced, s.capture_mm, s.character_mm, s.fit_mm, s.max_fit_mm);
  EXPECT_GT(s.traced, 100) << what;
  EXPECT_LE(s.character_mm, s.capture_mm + 2.0) << what;
  EXPECT_EQ(s.allocations, 0u) << what << ": the retargeting allocated";
}

void play_file(const std::string& what, const std::string& glb) {
  auto source = kiosk::test::import_file(glb);
  ASSERT_TRUE(source) << source.error().message;
  const auto bytes = kiosk::test::blob_of(*source);
  auto view = character::CharacterView::open(bytes, what);
  ASSERT_TRUE(view) << view.error().message;
  expect_on_route(what, play(*view));
}

TEST(CharacterRoute, DefaultGuidePlaysARouteWithItsFingertipOnIt) {
  play_file("guide 1.65 m (VRM 1.0)", kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm1));
}

TEST(CharacterRoute, OtherProportionsKeepTheFingertipOnTheRoute) {
  guidechar::GuideOptions small, tall;
  small.height_m = 1.45f;
  tall.height_m = 1.95f;
  play_file("guide 1.45 m (VRM 0.x)", kiosk::test::guide_glb(guidechar::GlbFlavour::kVrm0, small));
  play_file("guide 1.95 m (plain glTF)", kiosk::test::guide_glb(guidechar::GlbFlavour::kPlain, tall));
}

TEST(CharacterRoute, RealCc0CharacterPlaysARoute) {
  if (!std::filesystem::exists(kiosk::test::quaternius_path())) GTEST_SKIP() << "no " << kiosk::test::quaternius_path();
  play_file("quaternius (CC0, 1.82 m)", kiosk::test::quaternius_path());
}

}  // namespace
}  // namespace kiosk
