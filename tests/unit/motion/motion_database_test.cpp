// MotionDatabase: a compiled blob opens and decodes to the compiled poses; damaged blobs and
// bad indices are refused with the section named.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "blob/reader.hpp"
#include "blob/writer.hpp"
#include "mgc/compile.hpp"
#include "motion/motion_database.hpp"
#include "../mgc/tiny_set.hpp"

namespace kiosk::motion {
namespace {

struct Fixture {
  mgc::MotionSet set;
  std::vector<std::uint64_t> storage;  // 8-byte aligned copy of the blob
  std::span<const std::byte> bytes;
};

Fixture compiled() {
  static Clip a, b;
  a = mgc::testing::arm_clip(mgc::testing::smooth_frames(120, 0));
  b = mgc::testing::arm_clip(mgc::testing::smooth_frames(120, 2.0f));
  Fixture f;
  f.set = mgc::testing::empty_set();
  mgc::testing::add_take(f.set, "a", a);
  mgc::testing::add_take(f.set, "b", b);
  mgc::CompileOptions o;
  o.threshold.quantile = 1.0;  // every candidate: a well-connected tiny graph
  auto c = mgc::compile(f.set, o);
  EXPECT_TRUE(c.ok()) << c.error().message;
  f.storage.resize((c->blob.size() + 7) / 8);
  std::memcpy(f.storage.data(), c->blob.data(), c->blob.size());
  f.bytes = {reinterpret_cast<const std::byte*>(f.storage.data()), c->blob.size()};
  return f;
}

TEST(MotionDatabase, OpensAndDecodesTheCompiledPoses) {
  Fixture f = compiled();
  auto db = MotionDatabase::open(f.bytes, "tiny.blob");
  ASSERT_TRUE(db.ok()) << db.error().message;
  EXPECT_EQ(db->frame_count(), f.set.frame_count());
  EXPECT_EQ(db->joint_count(), 4);
  EXPECT_EQ(db->fingertip_joint(), 3);
  ASSERT_TRUE(db->explain_state().has_value());
  EXPECT_EQ(db->explain_state()->name, "explain");
  std::vector<Eigen::Quaternionf> local(4), rot(4), rot_ref(4);
  std::vector<Eigen::Vector3f> pos(4), pos_ref(4);
  for (std::uint32_t fr = 0; fr < db->frame_count(); ++fr) {
    db->decode_model_pose(fr, local, pos, rot);
    local_to_model(f.set.skeleton, f.set.pose(fr), pos_ref, rot_ref);
    EXPECT_LT((pos[3] - pos_ref[3]).norm(), 0.002f) << fr;
    const Eigen::Vector3f tip_board = pos_ref[3] - Eigen::Vector3f(0, f.set.board_lower_edge_m, 0);
    EXPECT_LT((to_eigen(db->fingertip_board_m()[fr]) - tip_board).norm(), 1e-6f);
  }
}

TEST(MotionDatabase, GraphEdgesStayInsideTheirState) {
  Fixture f = compiled();
  auto db = MotionDatabase::open(f.bytes, "tiny.blob");
  ASSERT_TRUE(db.ok()) << db.error().message;
  const StateView s = db->state(0);
  EXPECT_GT(s.graph_frames.size(), 100u);
  EXPECT_GT(s.transition_count, 0u);
  std::size_t jumps = 0;
  for (std::uint32_t fr : s.graph_frames) {
    for (const TransitionRecord& t : db->transitions(fr)) {
      EXPECT_TRUE(db->in_graph(t.to_frame));
      ++jumps;
    }
    if (auto next = db->next_frame(fr)) {
      EXPECT_EQ(*next, fr + 1);
    }
  }
  EXPECT_EQ(jumps, s.transition_count);
}

TEST(MotionDatabase, RefusesAFlippedByteNamingTheSection) {
  Fixture f = compiled();
  auto view = blob::BlobView::open(f.bytes, "tiny.blob");
  ASSERT_TRUE(view.ok());
  const auto sect = view->section(kTagGraphOffsets);
  ASSERT_TRUE(sect.has_value());
  const auto offset = static_cast<std::size_t>(sect->data() - f.bytes.data());
  reinterpret_cast<std::uint8_t*>(f.storage.data())[offset] ^= 0x40;
  auto db = MotionDatabase::open(f.bytes, "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("GOFF"), std::string::npos) << db.error().message;
}

// Rewrites the blob with one section replaced (hashes recomputed), so only the index check
// inside MotionDatabase can catch it.
template <class T>
std::vector<std::byte> with_section(std::span<const std::byte> bytes, std::uint32_t tag,
                                    const std::vector<T>& records) {
  auto view = blob::BlobView::open(bytes, "tiny.blob");
  blob::BlobWriter w(kMotionKind);
  for (const auto& e : view->sections()) {
    if (e.tag == tag) {
      w.add_array(tag, records);
    } else {
      w.add_section(e.tag, *view->section(e.tag), e.element_count);
    }
  }
  return *w.finish();
}

TEST(MotionDatabase, RefusesAnEdgeToAFrameThatDoesNotExist) {
  Fixture f = compiled();
  auto view = blob::BlobView::open(f.bytes, "tiny.blob");
  auto edges = view->required_array<TransitionRecord>(kTagGraphEdges);
  ASSERT_TRUE(edges.ok() && !edges->empty());
  std::vector<TransitionRecord> bad(edges->begin(), edges->end());
  bad[0].to_frame = 1000000;
  const auto blob = with_section(f.bytes, kTagGraphEdges, bad);
  auto db = MotionDatabase::open(blob, "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("GEDG"), std::string::npos) << db.error().message;
}

TEST(MotionDatabase, RefusesAParentThatFollowsItsChild) {
  Fixture f = compiled();
  auto view = blob::BlobView::open(f.bytes, "tiny.blob");
  auto joints = view->required_array<JointRecord>(kTagSkeleton);
  std::vector<JointRecord> bad(joints->begin(), joints->end());
  bad[1].parent = 2;
  auto db = MotionDatabase::open(with_section(f.bytes, kTagSkeleton, bad), "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("SKEL"), std::string::npos) << db.error().message;
}

TEST(MotionDatabase, RefusesAStateIdOutOfRange) {
  Fixture f = compiled();
  std::vector<std::uint8_t> states(f.set.frame_count(), 0);
  states[5] = 9;
  auto db = MotionDatabase::open(with_section(f.bytes, kTagFrameState, states), "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("FSTA"), std::string::npos) << db.error().message;
}

TEST(MotionDatabase, RefusesAStringOffsetOutsideTheTable) {
  Fixture f = compiled();
  auto view = blob::BlobView::open(f.bytes, "tiny.blob");
  auto takes = view->required_array<TakeRecord>(kTagTakes);
  std::vector<TakeRecord> bad(takes->begin(), takes->end());
  bad[0].name_offset = 1u << 30;
  auto db = MotionDatabase::open(with_section(f.bytes, kTagTakes, bad), "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("TAKE"), std::string::npos) << db.error().message;
}

TEST(MotionDatabase, RefusesANegativeOrNonFiniteTransitionDistance) {
  Fixture f = compiled();
  auto view = blob::BlobView::open(f.bytes, "tiny.blob");
  auto edges = view->required_array<TransitionRecord>(kTagGraphEdges);
  ASSERT_TRUE(edges.ok() && !edges->empty());
  for (float bad_distance : {-0.5f, std::numeric_limits<float>::infinity()}) {
    std::vector<TransitionRecord> bad(edges->begin(), edges->end());
    bad[0].distance_m = bad_distance;
    auto db = MotionDatabase::open(with_section(f.bytes, kTagGraphEdges, bad), "tiny.blob");
    ASSERT_FALSE(db.ok()) << bad_distance;
    EXPECT_NE(db.error().message.find("GEDG"), std::string::npos) << db.error().message;
  }
}

TEST(MotionDatabase, RefusesANaNStateThresholdAndANonPositiveBoard) {
  Fixture f = compiled();
  auto view = blob::BlobView::open(f.bytes, "tiny.blob");
  auto states = view->required_array<StateRecord>(kTagStates);
  std::vector<StateRecord> bad_states(states->begin(), states->end());
  bad_states[0].threshold_m = std::numeric_limits<float>::quiet_NaN();
  auto db = MotionDatabase::open(with_section(f.bytes, kTagStates, bad_states), "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("STAT"), std::string::npos) << db.error().message;
  auto header = view->required_array<MotionHeader>(kTagHeader);
  std::vector<MotionHeader> bad_header(header->begin(), header->end());
  bad_header[0].board_width_m = -1.0f;
  db = MotionDatabase::open(with_section(f.bytes, kTagHeader, bad_header), "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("MHDR"), std::string::npos) << db.error().message;
}

// The compiler keeps transitions under their state's threshold: a distance over it (an absurd
// cost, 3e38 overflowing the search's sums) is refused, as are unknown flags and reserved bytes.
TEST(MotionDatabase, RefusesADistanceOverItsStateThresholdAndNonZeroReserved) {
  Fixture f = compiled();
  auto view = blob::BlobView::open(f.bytes, "tiny.blob");
  auto edges = view->required_array<TransitionRecord>(kTagGraphEdges);
  ASSERT_TRUE(edges.ok() && !edges->empty());
  std::vector<TransitionRecord> huge(edges->begin(), edges->end());
  huge[0].distance_m = 3e38f;
  auto db = MotionDatabase::open(with_section(f.bytes, kTagGraphEdges, huge), "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("over its state's threshold"), std::string::npos) << db.error().message;
  std::vector<TransitionRecord> flagged(edges->begin(), edges->end());
  flagged[0].flags = 0x80;
  db = MotionDatabase::open(with_section(f.bytes, kTagGraphEdges, flagged), "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("unknown flag bits"), std::string::npos) << db.error().message;
  auto header = view->required_array<MotionHeader>(kTagHeader);
  std::vector<MotionHeader> reserved(header->begin(), header->end());
  reserved[0].reserved[0] = 1;
  db = MotionDatabase::open(with_section(f.bytes, kTagHeader, reserved), "tiny.blob");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("MHDR: reserved"), std::string::npos) << db.error().message;
}

// Writes the fuzz seeds (tests/fuzz/motion_blob/seeds) when KIOSK_WRITE_MOTION_SEEDS names a
// folder: the tiny compiled blob, and one with a short (3-frame) take.
TEST(MotionDatabase, WritesFuzzSeedsOnRequest) {
  const char* dir = std::getenv("KIOSK_WRITE_MOTION_SEEDS");
  if (!dir) GTEST_SKIP() << "set KIOSK_WRITE_MOTION_SEEDS=DIR to regenerate the fuzz seeds";
  static Clip a, b;
  a = mgc::testing::arm_clip(mgc::testing::smooth_frames(60, 0));
  b = mgc::testing::arm_clip(mgc::testing::smooth_frames(60, 1.0f));
  for (int variant = 0; variant < 2; ++variant) {
    mgc::MotionSet set = mgc::testing::empty_set();
    mgc::testing::add_take(set, "a", a);
    mgc::testing::add_take(set, "b", b);
    mgc::CompileOptions o;
    o.distance.window_frames = 5;
    o.threshold.quantile = 1.0;
    o.distance.align_2d = variant == 1;
    auto c = mgc::compile(set, o);
    ASSERT_TRUE(c.ok()) << c.error().message;
    ASSERT_TRUE(write_file_atomic(std::string(dir) + "/tiny_" + std::to_string(variant) + ".bin", c->blob).ok());
  }
}

}  // namespace
}  // namespace kiosk::motion
