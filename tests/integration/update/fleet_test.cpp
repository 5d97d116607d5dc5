// A fleet on one channel: a real nginx (Debian's nginx-light, its own config in a scratch
// folder, a free loopback port) serves the bundle at a limited rate; 20 kiosk-update processes
// pull it; nginx is stopped while every one of them is mid-download and started again. All 20
// must end on the new version, each having resumed its download (Range) rather than restarted,
// and a second round is answered 304 (ETag).

#include <chrono>
#include <optional>
#include <thread>

#include "nginx_server.hpp"
#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

constexpr int kPullers = 20;
constexpr long kRateBytesPerS = 512 * 1024;

class Fleet : public UpdateFixture {
 protected:
  void SetUp() override {
    UpdateFixture::SetUp();
    if (IsSkipped()) return;
    if (!NginxServer::available()) GTEST_SKIP() << "nginx (nginx-light) not installed";
    web_ = dir_ / "www";
    fs::create_directories(web_ / "channel");
    // nginx's workers run as nobody when the test runs as root: let them read the tree.
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
    nginx_.emplace(NginxOptions{dir_ / "nginx", web_, kRateBytesPerS, "", ""});
  }
  void TearDown() override {
    nginx_.reset();
    UpdateFixture::TearDown();
  }

  fs::path web_;
  std::optional<NginxServer> nginx_;
};

TEST_F(Fleet, TwentyPullersSurviveAServerRestartAndAllResume) {
  // The poster makes the bundle big enough that every download is in flight when nginx stops.
  BundleSpec spec;
  spec.content_version = 2;
  spec.blobs = {{BlobKind::motion, (default_content() / "motion.blob").string()},
                {BlobKind::map, (default_content() / "map.blob").string()},
                {BlobKind::poster, (default_content() / "poster.png").string()}};
  spec.key = keys_.secret_key;
  ASSERT_TRUE(write_bundle(spec, (web_ / "channel/content.bundle").string()));
  const auto bundle_size = fs::file_size(web_ / "channel/content.bundle");
  ASSERT_TRUE(nginx_->start()) << text_of(nginx_->error_log());
  const std::string url = nginx_->url("/channel/content.bundle");
  std::vector<pid_t> pullers;
  for (int i = 0; i < kPullers; ++i) {
    const fs::path data = dir_ / ("kiosk" + std::to_string(i));
    pullers.push_back(spawn_logged({kiosk_update_bin(),
                                    "watch",
                                    "--data",
                                    data.string(),
                                    "--key",
                                    (dir_ / "keys/bundle.pub").string(),
                                    "--firmware-version",
                                    "1.0",
                                    "--factory",
                                    default_content().string(),
                                    "--url",
                                    url,
                                    "--backoff-initial-ms",
                                    "200",
                                    "--backoff-max-ms",
                                    "1000",
                                    "--http-interval-ms",
                                    "500",
                                    "--exit-after-install",
                                    "--seconds",
                                    "120"},
                                   dir_ / ("kiosk" + std::to_string(i) + ".log")));
  }
  // Wait until every puller has part of the bundle, then take the server away for 2 s.
  const auto all_partway = [&] {
    for (int i = 0; i < kPullers; ++i) {
      std::error_code ec;
      const auto n = fs::file_size(dir_ / ("kiosk" + std::to_string(i)) / "download/download.part", ec);
      if (ec || n < 64 * 1024) return false;
    }
    return true;
  };
  for (int i = 0; i < 400 && !all_partway(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(all_partway()) << "downloads did not start";
  nginx_->stop();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_TRUE(nginx_->start()) << text_of(nginx_->error_log());
  for (int i = 0; i < kPullers; ++i) {
    int status = 0;
    ::waitpid(pullers[i], &status, 0);
    const std::string log = text_of(dir_ / ("kiosk" + std::to_string(i) + ".log"));
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "puller " << i << ":\n" << log;
    EXPECT_NE(log.find("resumed at byte"), std::string::npos) << "puller " << i << " restarted its download:\n" << log;
    auto s = read_state(dir_ / ("kiosk" + std::to_string(i)) / "content/state");
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_EQ(s->active_version, 2u) << "puller " << i;
    EXPECT_TRUE(fs::exists(dir_ / ("kiosk" + std::to_string(i)) / "content" / slot_name(s->active) / "poster.png"));
  }
  const std::string access = text_of(nginx_->access_log());
  const auto count = [&](const std::string& what) {
    long n = 0;
    for (std::size_t at = access.find(what); at != std::string::npos; at = access.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_GE(count("\" 206 "), kPullers) << access;
  // Bytes served in all: one bundle per kiosk and little more (a restart would double it).
  std::printf("bundle %llu bytes, %d kiosks; nginx answered %ld x 200, %ld x 206\n",
              static_cast<unsigned long long>(bundle_size), kPullers, static_cast<long>(count("\" 200 ")),
              static_cast<long>(count("\" 206 ")));
  // A second round, once kiosk0's content passed its health check: nothing new, answered 304.
  std::string out;
  ASSERT_EQ(run_tool({"mark-good", "--data", (dir_ / "kiosk0").string()}, &out), 0) << out;
  ASSERT_EQ(run_tool({"watch", "--data", (dir_ / "kiosk0").string(), "--key", (dir_ / "keys/bundle.pub").string(),
                      "--firmware-version", "1.0", "--url", url, "--seconds", "1"},
                     &out),
            0)
      << out;
  const std::string after = text_of(nginx_->access_log());
  EXPECT_NE(after.find("\" 304 "), std::string::npos) << after;
}

}  // namespace
}  // namespace kiosk::update::testing
