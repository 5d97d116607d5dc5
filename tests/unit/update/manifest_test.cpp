#include <gtest/gtest.h>

#include "update/manifest.hpp"

namespace kiosk::update {
namespace {

Manifest sample() {
  Manifest m;
  m.content_version = 7;
  m.min_firmware = *parse_firmware_version("1.2.0");
  m.created = "2026-12-21T13:40:00Z";
  Hash h{};
  h[0] = 0xab;
  m.blobs = {{BlobKind::motion, 128, 100, h}, {BlobKind::map, 256, 10, h}};
  return m;
}

TEST(Manifest, RoundTripsThroughText) {
  const Manifest m = sample();
  auto back = parse_manifest(format_manifest(m), 128, "t");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->content_version, 7u);
  EXPECT_EQ(back->min_firmware.text(), "1.2.0");
  EXPECT_EQ(back->created, m.created);
  EXPECT_FALSE(back->rollback);
  ASSERT_EQ(back->blobs.size(), 2u);
  EXPECT_EQ(back->blobs[1].kind, BlobKind::map);
  EXPECT_EQ(back->blobs[0].hash, m.blobs[0].hash);
}

std::string refusal(const std::string& text, std::uint64_t payload = 128) {
  auto r = parse_manifest(text, payload, "t");
  return r ? std::string("accepted") : r.error().message;
}

std::string edited(const std::string& from, const std::string& to) {
  std::string t = format_manifest(sample());
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return t.replace(at, from.size(), to);
}

TEST(Manifest, RefusesWhatItDoesNotKnow) {
  EXPECT_NE(refusal(edited("blob map", "blob mapp")).find("unknown blob kind"), std::string::npos);
  EXPECT_NE(refusal(edited("blob map 256", "blob motion 256")).find("second motion"), std::string::npos);
  EXPECT_NE(refusal(edited("content-version 7", "content-version 0")).find("content-version"), std::string::npos);
  EXPECT_NE(refusal(edited("content-version 7", "content-version 07")).find("content-version"), std::string::npos);
  EXPECT_NE(refusal(edited("rollback no", "rollback maybe")).find("rollback"), std::string::npos);
  EXPECT_NE(refusal(edited("created 2026", "created 20x6")).find("created"), std::string::npos);
  EXPECT_NE(refusal(edited("blake2b-256 ab", "blake2b-256 AB")).find("hash"), std::string::npos);
  EXPECT_NE(refusal(edited("blake2b-256 ab", "blake2b-256 a")).find("hash"), std::string::npos);
  EXPECT_NE(refusal(edited("kiosk-content-bundle 1", "kiosk-content-bundle 2")).find("kiosk-content-bundle"),
            std::string::npos);
  EXPECT_NE(refusal(edited("min-firmware 1.2.0", "min-firmware 1..2")).find("firmware"), std::string::npos);
}

TEST(Manifest, RefusesBlobsThatOverlapOrLeaveGaps) {
  EXPECT_NE(refusal(edited("blob map 256", "blob map 192")).find("does not start"), std::string::npos);
  EXPECT_NE(refusal(edited("blob map 256", "blob map 320")).find("does not start"), std::string::npos);
  EXPECT_NE(refusal(format_manifest(sample()), 64).find("does not start"), std::string::npos);
}

TEST(Manifest, NeedsBothBlobsAndTheFinalNewline) {
  std::string t = format_manifest(sample());
  EXPECT_NE(refusal(t.substr(0, t.size() - 1)).find("newline"), std::string::npos);
  Manifest m = sample();
  m.blobs.pop_back();
  EXPECT_NE(refusal(format_manifest(m)).find("needs a motion and a map"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::update
