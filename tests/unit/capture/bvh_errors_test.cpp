// BVH reader rejections: each names the file and the line and says what was wrong.
#include <gtest/gtest.h>

#include <string>

#include "capture/bvh.hpp"

namespace kiosk::capture {
namespace {

constexpr const char* kHeader = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 20 0
    }
  }
}
)";
// Line 16 onwards.
constexpr const char* kMotion =
    "MOTION\nFrames: 2\nFrame Time: 0.01\n10 20 30 40 50 60 70 80 90\n10 20 30 40 50 60 70 80 90\n";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string good() { return std::string(kHeader) + kMotion; }

// Expects a failure whose message starts with "bad.bvh:LINE:" and contains `what`.
void expect_error(const std::string& text, int line, const std::string& what, BvhReadOptions options = {}) {
  Result<BvhClip> r = parse_bvh(text, "bad.bvh", options);
  ASSERT_FALSE(r.ok()) << "accepted: " << text;
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind("bad.bvh:" + std::to_string(line) + ":", 0), 0u) << m;
  EXPECT_NE(m.find(what), std::string::npos) << m;
}

TEST(BvhErrors, GoodFileParses) { EXPECT_TRUE(parse_bvh(good(), "good.bvh").ok()); }

TEST(BvhErrors, EmptyFile) { expect_error("", 1, "expected the file to start with HIERARCHY"); }

TEST(BvhErrors, TruncatedInsideHierarchy) {
  const std::string text = good().substr(0, good().find("End Site"));
  expect_error(text, 10, "truncated: end of file inside 'Spine'");
}

TEST(BvhErrors, TruncatedOffset) {
  const std::string header = kHeader;
  expect_error(header.substr(0, header.find("OFFSET 0 0 0") + 10), 4, "OFFSET: expected a number, found end of file");
}

TEST(BvhErrors, TruncatedFrames) {
  expect_error(std::string(kHeader) + "MOTION\nFrames: 2\nFrame Time: 0.01\n1 2 3 4 5 6 7 8 9\n", 19, "truncated");
}

TEST(BvhErrors, TruncatedFrameLine) {
  expect_error(std::string(kHeader) +
                   "MOTION\nFrames: 2\nFrame Time: 0.01\n1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9 1 2 3 4 5 6 7 8 9\n",
               20, "more than 9 values");
}

TEST(BvhErrors, TooFewValuesOnAFrameLine) {
  expect_error(replace(good(), "70 80 90\n10", "70 80\n10"), 19, "frame 0 has 8 values, expected 9");
}

TEST(BvhErrors, TooManyValuesOnAFrameLine) {
  expect_error(replace(good(), "70 80 90\n10", "70 80 90 100\n10"), 19, "frame 0 has more than 9 values");
}

TEST(BvhErrors, NaNValue) { expect_error(replace(good(), "70 80 90\n10", "70 nan 90\n10"), 19, "NaN or infinite"); }
TEST(BvhErrors, InfValue) { expect_error(replace(good(), "70 80 90\n10", "70 inf 90\n10"), 19, "NaN or infinite"); }
TEST(BvhErrors, OverflowingValue) {
  expect_error(replace(good(), "70 80 90\n10", "70 1e999 90\n10"), 19, "not a number");
}
TEST(BvhErrors, GarbageValue) {
  expect_error(replace(good(), "70 80 90\n10", "70 8x 90\n10"), 19, "not a number: '8x'");
}
TEST(BvhErrors, NaNOffset) { expect_error(replace(good(), "OFFSET 0 10 0", "OFFSET 0 nan 0"), 8, "NaN or infinite"); }

TEST(BvhErrors, UnknownChannel) {
  expect_error(replace(good(), "3 Zrotation Xrotation Yrotation", "3 Zrotation Wrotation Yrotation"), 9,
               "unknown channel 'Wrotation'");
}

TEST(BvhErrors, DuplicateChannel) {
  expect_error(replace(good(), "3 Zrotation Xrotation Yrotation", "3 Zrotation Zrotation Yrotation"), 9, "given twice");
}

TEST(BvhErrors, BadChannelCount) {
  expect_error(replace(good(), "CHANNELS 3 Z", "CHANNELS 7 Z"), 9, "count from 0 to 6");
}

TEST(BvhErrors, MissingMotion) { expect_error(kHeader, 16, "missing MOTION"); }

TEST(BvhErrors, MisspelledMotion) {
  expect_error(replace(good(), "MOTION", "MOTON"), 16, "missing MOTION: found 'MOTON'");
}

TEST(BvhErrors, ZeroFrames) { expect_error(replace(good(), "Frames: 2", "Frames: 0"), 17, "Frames: must be positive"); }
TEST(BvhErrors, NegativeFrames) {
  expect_error(replace(good(), "Frames: 2", "Frames: -3"), 17, "Frames: must be positive");
}
TEST(BvhErrors, FractionalFrames) { expect_error(replace(good(), "Frames: 2", "Frames: 2.5"), 17, "whole number"); }
TEST(BvhErrors, ZeroFrameTime) { expect_error(replace(good(), "Time: 0.01", "Time: 0"), 18, "Frame Time"); }
TEST(BvhErrors, NegativeFrameTime) { expect_error(replace(good(), "Time: 0.01", "Time: -0.01"), 18, "Frame Time"); }
TEST(BvhErrors, MissingFrameTime) {
  expect_error(replace(good(), "Frame Time: 0.01", ""), 19, "expected 'Frame Time:'");
}

TEST(BvhErrors, AbsurdFrameCountRefusedBeforeAllocating) {
  expect_error(replace(good(), "Frames: 2", "Frames: 1000000000000"), 19, "absurd size");
}

TEST(BvhErrors, FrameCountTheTextCannotHold) {
  expect_error(replace(good(), "Frames: 2", "Frames: 2000000"), 19, "cannot fit");
}

TEST(BvhErrors, CapOnValuesIsConfigurable) {
  BvhReadOptions options;
  options.max_values = 10;
  expect_error(good(), 19, "over the cap of 10 values", options);
}

TEST(BvhErrors, CapOnBytes) {
  BvhReadOptions options;
  options.max_bytes = 10;
  Result<BvhClip> r = parse_bvh(good(), "bad.bvh", options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("bad.bvh: absurd size"), std::string::npos);
}

TEST(BvhErrors, ExtraClosingBrace) {
  expect_error(replace(good(), "MOTION", "}\nMOTION"), 16, "missing MOTION: found '}'");
}

TEST(BvhErrors, MissingOpeningBrace) {
  expect_error(replace(good(), "JOINT Spine\n  {", "JOINT Spine\n"), 8, "expected '{'");
}

TEST(BvhErrors, JointInsideEndSite) {
  expect_error(replace(good(), "OFFSET 0 20 0", "OFFSET 0 20 0\n JOINT x { OFFSET 0 0 0 }"), 13,
               "an End Site cannot contain joints");
}

TEST(BvhErrors, ChannelsInEndSite) {
  expect_error(replace(good(), "OFFSET 0 20 0", "OFFSET 0 20 0 CHANNELS 1 Xrotation"), 12,
               "an End Site has no CHANNELS");
}

TEST(BvhErrors, MissingOffset) { expect_error(replace(good(), "OFFSET 0 20 0", ""), 13, "has no OFFSET"); }
TEST(BvhErrors, SecondOffset) {
  expect_error(replace(good(), "OFFSET 0 20 0", "OFFSET 0 20 0 OFFSET 1 1 1"), 12, "second OFFSET");
}

TEST(BvhErrors, UnexpectedWord) {
  expect_error(replace(good(), "JOINT Spine", "BONE Spine"), 6, "unexpected 'BONE' in 'Hips'");
}

TEST(BvhErrors, DuplicateJointName) {
  expect_error(replace(good(), "JOINT Spine", "JOINT Hips"), 6, "duplicate joint name 'Hips'");
}

TEST(BvhErrors, SeveralRoots) {
  expect_error(replace(good(), "MOTION", "ROOT Other\n{ OFFSET 0 0 0 }\nMOTION"), 16, "several roots");
}

TEST(BvhErrors, NoChannelsAtAll) {
  const std::string text = "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n\n";
  expect_error(text, 9, "no channels");
}

TEST(BvhErrors, DeepNestingIsRefusedWithoutCrashing) {
  std::string text = "HIERARCHY\nROOT a\n{\n";
  for (int i = 0; i < 20000; ++i) text += "JOINT j" + std::to_string(i) + " {\n";
  Result<BvhClip> r = parse_bvh(text, "bad.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("absurd size: more than 10000 joints"), std::string::npos) << r.error().message;
}

TEST(BvhErrors, MissingFileNamesThePath) {
  Result<BvhClip> r = read_bvh("/nonexistent/take.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("/nonexistent/take.bvh"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::capture
