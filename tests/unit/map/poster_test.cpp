#include "mapc/poster.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "map_fixture.hpp"

namespace kiosk::map::testing {
namespace {

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23).
std::pair<int, int> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  auto be = [&](int at) { return int(h[at]) << 24 | int(h[at + 1]) << 16 | int(h[at + 2]) << 8 | int(h[at + 3]); };
  return {be(16), be(20)};
}

TEST(Poster, PixelSizeIsBoardSizeTimesDpi) {
  auto s = make_source({{"a", {10, 10}}, {"b", {50, 10}}}, {{"a", "b"}}, "a");
  add_destination(s, "hall", "b", "Hall", "講堂");
  auto compiled = mapsrc::compile_map(s);
  ASSERT_TRUE(compiled.ok());
  const auto path = (std::filesystem::temp_directory_path() / "map_poster_test.png").string();
  ASSERT_TRUE(mapsrc::write_poster(s, *compiled, {path, 40.0}).ok());
  const auto [w, h] = png_size(path);
  EXPECT_EQ(w, 1890);  // 1.2 m / 0.0254 m × 40 = 1889.76
  EXPECT_EQ(h, 1417);  // 0.9 m / 0.0254 m × 40 = 1417.32
  const auto px = mapsrc::poster_pixels(s.board, 40.0);
  EXPECT_EQ(px.width, w);
  EXPECT_EQ(px.height, h);
  std::filesystem::remove(path);
}

TEST(Poster, PdfIsWrittenAndBadNamesAreRefused) {
  auto s = make_source({{"a", {10, 10}}, {"b", {50, 10}}}, {{"a", "b"}}, "a");
  auto compiled = mapsrc::compile_map(s);
  ASSERT_TRUE(compiled.ok());
  const auto pdf = (std::filesystem::temp_directory_path() / "map_poster_test.pdf").string();
  ASSERT_TRUE(mapsrc::write_poster(s, *compiled, {pdf, 150.0}).ok());
  EXPECT_GT(std::filesystem::file_size(pdf), 500u);
  std::filesystem::remove(pdf);
  EXPECT_FALSE(mapsrc::write_poster(s, *compiled, {"/tmp/poster.gif", 150.0}).ok());
}

}  // namespace
}  // namespace kiosk::map::testing
