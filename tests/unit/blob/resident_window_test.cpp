// Bounded residency (core/resident_window.hpp) through the blob reader: opening a mapped 24 MB
// blob with a window leaves a few MiB of it resident, opening it without leaves all of it (so
// the measure is sound), and both accept the same blob; a damaged section is refused either way.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "blob/reader.hpp"
#include "blob/writer.hpp"
#include "core/file_io.hpp"
#include "core/resident_window.hpp"

namespace kiosk::blob {
namespace {

namespace fs = std::filesystem;

constexpr std::uint32_t kKind = fourcc("TEST");
constexpr std::size_t kSectionBytes = std::size_t{24} << 20;

long rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

class ResidentWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() / ("resident_window_test." + std::to_string(::getpid()))).string();
    BlobWriter w(kKind);
    std::vector<std::uint64_t> values(kSectionBytes / 8);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = i * 0x9e3779b97f4a7c15ull;
    w.add_array(fourcc("BIGS"), values);
    ASSERT_TRUE(w.write_file(path_));
  }
  void TearDown() override { fs::remove(path_); }

  // Resident growth (kB) of opening the mapped blob, with a window or without.
  long growth_kb(bool windowed, bool* opened) {
    auto file = MappedFile::open(path_);
    EXPECT_TRUE(file);
    ResidentWindow window(file->bytes());
    const long before = rss_kb();
    auto view = BlobView::open(file->bytes(), path_, kKind, windowed ? &window : nullptr);
    *opened = static_cast<bool>(view);
    if (windowed) {
      EXPECT_GE(window.releases(), kSectionBytes / ResidentWindow::kDefaultWindowBytes);
    }
    return rss_kb() - before;
  }

  std::string path_;
};

TEST_F(ResidentWindowTest, WindowKeepsAFewMiBResidentOfA24MBBlob) {
  bool opened = false;
  const long windowed = growth_kb(true, &opened);
  EXPECT_TRUE(opened);
  const long whole = growth_kb(false, &opened);
  EXPECT_TRUE(opened);
  EXPECT_GT(whole, 20 * 1024) << "without a window the scan should leave the blob resident";
  EXPECT_LT(windowed, 4 * 1024) << "with a 2 MiB window";
}

TEST_F(ResidentWindowTest, DamagedSectionRefusedWithAWindowToo) {
  {
    auto bytes = *read_file_bytes(path_);
    bytes[bytes.size() - 4096] ^= std::byte{1};
    ASSERT_TRUE(write_file_atomic(path_, bytes));
  }
  auto file = MappedFile::open(path_);
  ASSERT_TRUE(file);
  ResidentWindow window(file->bytes());
  auto view = BlobView::open(file->bytes(), path_, kKind, &window);
  ASSERT_FALSE(view);
  EXPECT_NE(view.error().message.find("hash mismatch"), std::string::npos) << view.error().message;
}

TEST(ResidentWindow, DefaultWindowDoesNothing) {
  ResidentWindow none;
  none.advance(std::size_t{1} << 30);
  none.release();
  EXPECT_EQ(none.releases(), 0u);
}

}  // namespace
}  // namespace kiosk::blob
