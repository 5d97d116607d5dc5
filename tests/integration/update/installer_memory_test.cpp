// The installer's memory peak stays under 16 MB whatever the bundle's size (issue 20): a
// 64 MB bundle (the default motion.blob grown by a section no reader knows, which the container
// still hashes, and the bundle too) is made at test time in a temp folder and installed by
// `kiosk-update install` as a child process; its peak resident set (ru_maxrss from wait4: every
// resident page, the blobs' mapped pages under validation included) must stay under 16 MB.
// ru_maxrss also counts the forked copy of this test before the exec, so this process's own
// resident set at the fork is checked to be under the limit too: the bound is then the
// installer's.
#include <sys/resource.h>

#include <fstream>
#include <iostream>

#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

constexpr long kLimitKb = 16 * 1024;

long own_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

// motion.blob plus a `pad_bytes` section of varied bytes (not zeros: nothing sparse).
std::string padded_motion(const fs::path& out, std::size_t pad_bytes) {
  auto original = read_file_bytes((default_content() / "motion.blob").string());
  auto view = blob::BlobView::open(*original, "motion.blob");
  blob::BlobWriter w(view->header().kind);
  w.set_content_version(view->header().content_version);
  for (const auto& e : view->sections()) w.add_section(e.tag, *view->section(e.tag), e.element_count);
  std::vector<std::uint64_t> pad(pad_bytes / 8);
  std::uint64_t x = 0x9e3779b97f4a7c15ull;
  for (auto& v : pad) v = (x ^= x << 13, x ^= x >> 7, x ^= x << 17);
  w.add_section(blob::fourcc("PADX"), std::as_bytes(std::span(pad)), pad.size() * 8);
  EXPECT_TRUE(w.write_file(out.string()));
  return out.string();
}

class InstallerMemory : public UpdateFixture {};

TEST_F(InstallerMemory, PeakStaysUnder16MBFor64MBBundle) {
  const std::string motion = padded_motion(dir_ / "bundles" / "motion-64mb.blob", std::size_t{62} << 20);
  const std::string big = bundle({.version = 1, .motion = motion}, "content-64mb.bundle");
  fs::remove(motion);
  ASSERT_GT(fs::file_size(big), std::uintmax_t{64} << 20);

  const long rss_at_fork_kb = own_rss_kb();
  ASSERT_LT(rss_at_fork_kb, kLimitKb) << "this test's own resident set would hide the installer's";
  std::vector<std::string> args = {kiosk_update_bin(), "install", big};
  for (const auto& a : common_args()) args.push_back(a);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ASSERT_EQ(::wait4(pid, &status, 0, &usage), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "kiosk-update install failed";
  EXPECT_EQ(state().active_version, 1u);
  EXPECT_LT(usage.ru_maxrss, kLimitKb) << "installer peak " << usage.ru_maxrss
                                       << " kB (this test at the fork: " << rss_at_fork_kb << " kB)";
  std::cout << "installer peak resident set " << usage.ru_maxrss << " kB for a " << fs::file_size(big) / (1 << 20)
            << " MB bundle\n";
}

}  // namespace
}  // namespace kiosk::update::testing
