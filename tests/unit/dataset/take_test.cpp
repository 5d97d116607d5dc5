// Visitor tracks (CSV) and per-frame labels from annotation tracks.
#include <gtest/gtest.h>

#include "dataset/take.hpp"

namespace kiosk::dataset {
namespace {

TEST(VisitorCsv, ReadsPositionsInMetresAndInterpolates) {
  auto t = parse_visitor_csv(
      "time_s,x,y,z,facing_x,facing_y,facing_z\n0,100,0,0,0,0,1\n"
      "1,200,0,0,0,0,2\n",
      "v.csv", 0.01);
  ASSERT_TRUE(t) << t.error().message;
  ASSERT_EQ(t->times_s.size(), 2u);
  EXPECT_TRUE(t->position_at(0.5).isApprox(Eigen::Vector3d(1.5, 0, 0)));
  EXPECT_TRUE(t->position_at(9).isApprox(Eigen::Vector3d(2, 0, 0)));
  EXPECT_TRUE(t->facing[1].isApprox(Eigen::Vector3d(0, 0, 1)));
}

TEST(VisitorCsv, RejectsBadRowsWithLineNumbers) {
  auto t = parse_visitor_csv("time_s,x,y,z,facing_x,facing_y,facing_z\n0,1,2\n", "v.csv", 1);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("v.csv:2"), std::string::npos);
  auto u = parse_visitor_csv("0,1,2,3,0,0,1\n0,1,2,3,0,0,1\n", "v.csv", 1);
  ASSERT_FALSE(u);
  EXPECT_NE(u.error().message.find("time_s must increase"), std::string::npos);
}

TEST(Labels, FramesTakeTheLabelOfTheElementCoveringTheirTime) {
  capture::Annotation a;
  a.tracks.push_back({"states", {{0.0, 0.1, "idle"}, {0.1, 0.2, "explain"}}});
  auto labels = labels_per_frame(a, "states", 30, 8);
  ASSERT_EQ(labels.size(), 8u);
  EXPECT_EQ(labels[0], "idle");
  EXPECT_EQ(labels[2], "idle");
  EXPECT_EQ(labels[3], "explain");
  EXPECT_EQ(labels[5], "explain");
  EXPECT_EQ(labels[6], "");
  EXPECT_EQ(labels_per_frame(a, "contact", 30, 3)[0], "");
}

}  // namespace
}  // namespace kiosk::dataset
