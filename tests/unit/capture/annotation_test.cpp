// Annotations: Anvil XML and CSV, their round trip, and every rejection.
#include "capture/annotation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace kiosk::capture {
namespace {

constexpr const char* kAnvil = R"(<?xml version="1.0" encoding="UTF-8"?>
<annotation>
  <head><video src="take01.avi"/></head>
  <body>
    <track name="states" type="primary">
      <el index="1" start="2.5" end="4.0">
        <attribute name="state">point</attribute>
      </el>
      <el index="0" start="0" end="2.5">
        <attribute name="comment">hello</attribute>
        <attribute name="state">greet</attribute>
      </el>
    </track>
    <track name="gaze" type="primary">
      <el index="0" start="1" end="2"><attribute name="state">visitor</attribute></el>
    </track>
  </body>
</annotation>
)";

void expect_error(const Result<Annotation>& r, const std::string& prefix, const std::string& what) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind(prefix, 0), 0u) << r.error().message;
  EXPECT_NE(r.error().message.find(what), std::string::npos) << r.error().message;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(Anvil, ReadsTracksSortedWithLabels) {
  Result<Annotation> r = parse_anvil(kAnvil, "take.anvil", "state");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->tracks.size(), 2u);
  const AnnotationTrack* states = r->find_track("states");
  ASSERT_NE(states, nullptr);
  ASSERT_EQ(states->elements.size(), 2u);
  EXPECT_EQ(states->elements[0].label, "greet");
  EXPECT_DOUBLE_EQ(states->elements[0].start_s, 0);
  EXPECT_DOUBLE_EQ(states->elements[1].end_s, 4.0);
  EXPECT_EQ(r->find_track("gaze")->elements[0].label, "visitor");
}

TEST(Anvil, FirstAttributeIsTheLabelByDefault) {
  Result<Annotation> r = parse_anvil(kAnvil, "take.anvil");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->find_track("states")->elements[0].label, "hello");
  EXPECT_EQ(r->find_track("missing"), nullptr);
}

TEST(Anvil, MissingNamedAttributeIsAnError) {
  expect_error(parse_anvil(replace(kAnvil, "name=\"state\">point", "name=\"mood\">point"), "take.anvil", "state"),
               "take.anvil:6:", "el index=1: no attribute named 'state'");
}

TEST(Anvil, RejectsMalformedXmlWithLine) {
  expect_error(parse_anvil(replace(kAnvil, "</track>", "</trak>"), "take.anvil"), "take.anvil:", "XML:");
}

TEST(Anvil, RejectsMissingAnnotation) {
  expect_error(parse_anvil("<other/>", "take.anvil"), "take.anvil:", "no <annotation>");
}

TEST(Anvil, RejectsMissingBody) {
  expect_error(parse_anvil("<annotation>\n<head/>\n</annotation>", "take.anvil"), "take.anvil:1:", "no <body>");
}

TEST(Anvil, RejectsTrackWithoutName) {
  expect_error(parse_anvil(replace(kAnvil, "name=\"gaze\"", ""), "take.anvil"), "take.anvil:14:", "without a name");
}

TEST(Anvil, RejectsDuplicateTrack) {
  expect_error(parse_anvil(replace(kAnvil, "name=\"gaze\"", "name=\"states\""), "take.anvil"),
               "take.anvil:14:", "second track named 'states'");
}

TEST(Anvil, RejectsMissingStart) {
  expect_error(parse_anvil(replace(kAnvil, "start=\"2.5\" ", ""), "take.anvil"),
               "take.anvil:6:", "track 'states' el index=1: missing or bad start");
}

TEST(Anvil, RejectsBadEnd) {
  expect_error(parse_anvil(replace(kAnvil, "end=\"4.0\"", "end=\"soon\""), "take.anvil"),
               "take.anvil:6:", "el index=1: missing or bad end");
}

TEST(Anvil, RejectsNonFiniteTime) {
  expect_error(parse_anvil(replace(kAnvil, "end=\"4.0\"", "end=\"inf\""), "take.anvil"), "take.anvil:6:", "bad end");
}

TEST(Anvil, RejectsEndBeforeStart) {
  expect_error(parse_anvil(replace(kAnvil, "end=\"4.0\"", "end=\"1.0\""), "take.anvil"),
               "take.anvil:6:", "end is not after start");
}

TEST(Anvil, RejectsNegativeStart) {
  expect_error(parse_anvil(replace(kAnvil, "start=\"0\"", "start=\"-1\""), "take.anvil"),
               "take.anvil:9:", "negative start");
}

TEST(Anvil, RejectsOverlap) {
  expect_error(parse_anvil(replace(kAnvil, "start=\"2.5\"", "start=\"2.0\""), "take.anvil"),
               "take.anvil:6:", "el index=1: overlaps");
}

TEST(Anvil, RejectsElementWithoutAttribute) {
  expect_error(parse_anvil(replace(kAnvil, "<attribute name=\"state\">visitor</attribute>", ""), "take.anvil"),
               "take.anvil:15:", "track 'gaze' el index=0: no attribute");
}

TEST(Anvil, RejectsEmptyLabel) {
  expect_error(parse_anvil(replace(kAnvil, ">point<", "> <"), "take.anvil", "state"), "take.anvil:6:", "empty label");
}

TEST(Anvil, FormatThenParseRoundTrips) {
  Annotation a;
  a.tracks.push_back({"states", {{0, 1.25, "greet"}, {1.25, 3.1, "point & <trace>"}}});
  const std::string xml = format_anvil(a, "take.avi");
  Result<Annotation> r = parse_anvil(xml, "round.anvil");
  ASSERT_TRUE(r.ok()) << r.error().message << "\n" << xml;
  ASSERT_EQ(r->tracks.size(), 1u);
  ASSERT_EQ(r->tracks[0].elements.size(), 2u);
  EXPECT_EQ(r->tracks[0].elements[1].label, "point & <trace>");
  EXPECT_DOUBLE_EQ(r->tracks[0].elements[1].end_s, 3.1);
}

TEST(Anvil, WriteAndReadThroughFiles) {
  Annotation a;
  a.tracks.push_back({"states", {{0, 2, "greet"}}});
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "kiosk_annotation_test.anvil").string();
  ASSERT_TRUE(write_anvil(path, a).ok());
  Result<Annotation> r = read_annotation(path);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->tracks[0].elements[0].label, "greet");
  std::filesystem::remove(path);
  expect_error(read_anvil(path), path, "");
}

TEST(AnnotationCsv, ReadsWithHeader) {
  Result<Annotation> r = parse_annotation_csv("start_s,end_s,state\r\n2, 3.5 ,point\n0,2,greet\n\n", "s.csv");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->tracks.size(), 1u);
  EXPECT_EQ(r->tracks[0].name, "states");
  ASSERT_EQ(r->tracks[0].elements.size(), 2u);
  EXPECT_EQ(r->tracks[0].elements[0].label, "greet");
  EXPECT_DOUBLE_EQ(r->tracks[0].elements[1].end_s, 3.5);
}

TEST(AnnotationCsv, ReadsWithoutHeader) {
  Result<Annotation> r = parse_annotation_csv("0,1,greet", "s.csv");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->tracks[0].elements.size(), 1u);
}

TEST(AnnotationCsv, RejectsWrongFieldCount) {
  expect_error(parse_annotation_csv("start_s,end_s,state\n0,1\n", "s.csv"), "s.csv:2:", "expected 3 fields");
  expect_error(parse_annotation_csv("0,1,a,b\n", "s.csv"), "s.csv:1:", "expected 3 fields");
}

TEST(AnnotationCsv, RejectsBadNumbers) {
  expect_error(parse_annotation_csv("0,1,a\nx,2,b\n", "s.csv"), "s.csv:2:", "bad start 'x'");
  expect_error(parse_annotation_csv("0,nan,a\n", "s.csv"), "s.csv:1:", "bad end");
}

TEST(AnnotationCsv, RejectsEmptyState) {
  expect_error(parse_annotation_csv("0,1,\n", "s.csv"), "s.csv:1:", "empty state");
}

TEST(AnnotationCsv, RejectsEndNotAfterStart) {
  expect_error(parse_annotation_csv("1,1,a\n", "s.csv"), "s.csv:1:", "end is not after start");
}

TEST(AnnotationCsv, RejectsOverlap) {
  expect_error(parse_annotation_csv("0,2,a\n1,3,b\n", "s.csv"), "s.csv:2:", "overlaps");
}

TEST(Annotation, UnknownExtensionIsRefused) {
  expect_error(read_annotation("take.txt"), "take.txt:", "unknown annotation format");
}

}  // namespace
}  // namespace kiosk::capture
