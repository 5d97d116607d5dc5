// A fleet on one channel: a real nginx (Debian's nginx-light, its own config in a scratch
// folder, a free loopback port) serves the bundle at a limited rate; 20 kiosk-update processes
// pull it; nginx is stopped while every one of them is mid-download and started again. All 20
// must end on the new version, each having resumed its download (Range) rather than restarted,
// and a second round is answered 304 (ETag).
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

constexpr int kPullers = 20;

int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(fd);
  return ntohs(a.sin_port);
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

class Fleet : public UpdateFixture {
 protected:
  void SetUp() override {
    UpdateFixture::SetUp();
    if (IsSkipped()) return;
    if (!fs::exists("/usr/sbin/nginx")) GTEST_SKIP() << "nginx (nginx-light) not installed";
    port_ = free_loopback_port();
    web_ = dir_ / "www";
    fs::create_directories(web_ / "channel");
    fs::create_directories(dir_ / "nginx/tmp");
    std::ofstream(dir_ / "nginx/nginx.conf")
        << "daemon off;\nworker_processes 1;\npid " << (dir_ / "nginx/nginx.pid").string() << ";\n"
        << "error_log " << (dir_ / "nginx/error.log").string() << ";\n"
        << "events { worker_connections 512; }\n"
        << "http {\n  access_log " << (dir_ / "nginx/access.log").string() << ";\n"
        << "  client_body_temp_path " << (dir_ / "nginx/tmp").string() << ";\n"
        << "  proxy_temp_path " << (dir_ / "nginx/tmp").string() << ";\n"
        << "  fastcgi_temp_path " << (dir_ / "nginx/tmp").string() << ";\n"
        << "  uwsgi_temp_path " << (dir_ / "nginx/tmp").string() << ";\n"
        << "  scgi_temp_path " << (dir_ / "nginx/tmp").string() << ";\n"
        << "  server {\n    listen 127.0.0.1:" << port_ << ";\n    root " << web_.string() << ";\n"
        << "    location / { limit_rate " << kRateBytesPerS << "; }\n  }\n}\n";
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
  }
  void TearDown() override {
    stop_nginx();
    UpdateFixture::TearDown();
  }

  void start_nginx() {
    nginx_ = spawn({"/usr/sbin/nginx", "-p", (dir_ / "nginx").string(), "-c", (dir_ / "nginx/nginx.conf").string()},
                   dir_ / "nginx/stdout.log");
    for (int i = 0; i < 100; ++i) {  // until it accepts
      const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<std::uint16_t>(port_));
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      const bool up = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      ::close(fd);
      if (up) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    FAIL() << "nginx did not start: " << text_of(dir_ / "nginx/error.log");
  }
  void stop_nginx() {
    if (nginx_ <= 0) return;
    ::kill(nginx_, SIGTERM);  // fast shutdown: open connections are dropped
    int status = 0;
    ::waitpid(nginx_, &status, 0);
    nginx_ = -1;
  }

  static constexpr int kRateBytesPerS = 512 * 1024;
  int port_ = 0;
  fs::path web_;
  pid_t nginx_ = -1;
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
  start_nginx();
  const std::string url = "http://127.0.0.1:" + std::to_string(port_) + "/channel/content.bundle";
  std::vector<pid_t> pullers;
  for (int i = 0; i < kPullers; ++i) {
    const fs::path data = dir_ / ("kiosk" + std::to_string(i));
    pullers.push_back(spawn({kiosk_update_bin(), "watch", "--data", data.string(), "--key", (dir_ / "keys/bundle.pub").string(),
                             "--firmware-version", "1.0", "--factory", default_content().string(), "--url", url,
                             "--backoff-initial-ms", "200", "--backoff-max-ms", "1000", "--http-interval-ms", "500",
                             "--exit-after-install", "--timeout-s", "120"},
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
  stop_nginx();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  start_nginx();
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
  const std::string access = text_of(dir_ / "nginx/access.log");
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
  // A second round: nothing new, answered 304.
  std::string out;
  ASSERT_EQ(run_tool({"watch", "--data", (dir_ / "kiosk0").string(), "--key", (dir_ / "keys/bundle.pub").string(),
                      "--firmware-version", "1.0", "--url", url, "--timeout-s", "1"},
                     &out),
            0)
      << out;
  const std::string after = text_of(dir_ / "nginx/access.log");
  EXPECT_NE(after.find("\" 304 "), std::string::npos) << after;
}

}  // namespace
}  // namespace kiosk::update::testing
