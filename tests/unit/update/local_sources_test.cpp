#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "firmware/update/local_sources.hpp"

namespace kiosk::update {
namespace {

namespace fs = std::filesystem;

TEST(Mountinfo, ReadsMountPointsWithEscapes) {
  const std::string text =
      "22 1 8:1 / / rw,relatime shared:1 - ext4 /dev/sda1 rw\n"
      "98 22 8:17 / /media/USB\\040STICK rw,nosuid - vfat /dev/sdb1 rw\n";
  auto points = parse_mountinfo(text, "mi");
  ASSERT_TRUE(points) << points.error().message;
  ASSERT_EQ(points->size(), 2u);
  EXPECT_EQ((*points)[1], "/media/USB STICK");
  EXPECT_FALSE(parse_mountinfo("garbage\n", "mi"));
}

TEST(UsbWatcher, FindsBundlesOnlyOnNewlyMountedFilesystems) {
  const fs::path dir = fs::temp_directory_path() / ("usb_watch." + std::to_string(::getpid()));
  fs::create_directories(dir / "old");
  fs::create_directories(dir / "stick");
  std::ofstream(dir / "old/a.bundle") << "x";
  std::ofstream(dir / "stick/new.bundle") << "x";
  std::ofstream(dir / "stick/new.bundle.part") << "x";
  std::ofstream(dir / "stick/.hidden.bundle") << "x";
  const auto line = [](const fs::path& p) { return "30 1 8:1 / " + p.string() + " rw - ext4 /dev/x rw\n"; };
  const fs::path mi = dir / "mountinfo";
  std::ofstream(mi) << line("/") << line(dir / "old");
  UsbWatcher watcher(mi);
  ASSERT_TRUE(watcher.start());
  EXPECT_TRUE(watcher.poll()->empty());
  std::ofstream(mi) << line("/") << line(dir / "old") << line(dir / "stick");
  auto found = watcher.poll();
  ASSERT_TRUE(found);
  ASSERT_EQ(found->size(), 1u);
  EXPECT_EQ((*found)[0], dir / "stick/new.bundle");
  EXPECT_TRUE(watcher.poll()->empty());  // still mounted: not new again
  std::ofstream(mi) << line("/");
  EXPECT_TRUE(watcher.poll()->empty());
  std::ofstream(mi) << line("/") << line(dir / "stick");
  EXPECT_EQ(watcher.poll()->size(), 1u);  // plugged in again
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kiosk::update
