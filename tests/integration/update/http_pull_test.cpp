// HttpPuller against a real nginx: backoff doubles and is capped, a partial download whose ETag
// no longer matches starts over (If-Range), a complete one is answered 304 next time, and TLS
// is accepted with the pinned CA and refused with another.
#include <fstream>
#include <optional>

#include "firmware/update/http_pull.hpp"
#include "nginx_server.hpp"
#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

class HttpPull : public UpdateFixture {
 protected:
  void SetUp() override {
    UpdateFixture::SetUp();
    if (IsSkipped()) return;
    if (!NginxServer::available()) GTEST_SKIP() << "nginx (nginx-light) not installed";
    fs::create_directories(dir_ / "www");
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
    fs::copy_file(bundle({.version = 1}), dir_ / "www/content.bundle");
  }

  PullOptions options(const std::string& url) const {
    PullOptions o;
    o.url = url;
    o.work_dir = dir_ / "download";
    o.backoff_initial_ms = 100;
    o.backoff_max_ms = 1000;
    o.connect_timeout_ms = 2000;
    return o;
  }

  // A CA, and a server certificate for 127.0.0.1 signed by it (openssl from the shell).
  bool make_ca_and_server_cert(const std::string& name) {
    const std::string d = (dir_ / name).string();
    fs::create_directories(d);
    const std::string cmd =
        "cd '" + d +
        "' && openssl req -x509 -newkey rsa:2048 -nodes -keyout ca.key -out ca.pem -days 2 -subj /CN=" + name +
        "-ca && openssl req -newkey rsa:2048 -nodes -keyout server.key -out server.csr -subj /CN=127.0.0.1 && "
        "printf 'subjectAltName=IP:127.0.0.1\\n' > san.ext && "
        "openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out server.pem -days 2 -extfile "
        "san.ext";
    return std::system(("(" + cmd + ") >'" + d + "/openssl.log' 2>&1").c_str()) == 0;
  }
};

TEST_F(HttpPull, BackoffDoublesWithJitterAndIsCapped) {
  HttpPuller puller(options("http://127.0.0.1:" + std::to_string(free_loopback_port()) + "/content.bundle"));
  const double expected[] = {100, 200, 400, 800, 1000, 1000};
  for (double want : expected) {
    const PullResult r = puller.fetch();
    EXPECT_EQ(r.outcome, PullOutcome::failed);
    const double got = puller.next_delay_ms();
    EXPECT_GE(got, std::min(want * 0.75, 1000.0)) << r.message;
    EXPECT_LE(got, std::min(want * 1.25, 1000.0));
  }
}

TEST_F(HttpPull, AStalePartialStartsOverAndACompleteOneIsNotFetchedAgain) {
  NginxServer nginx({dir_ / "nginx", dir_ / "www", 0, "", ""});
  ASSERT_TRUE(nginx.start()) << text_of(nginx.error_log());
  fs::create_directories(dir_ / "download");
  std::ofstream(dir_ / "download/download.part") << std::string(1000, 'x');
  std::ofstream(dir_ / "download/download.part.etag") << "\"stale-etag\"";
  HttpPuller puller(options(nginx.url("/content.bundle")));
  PullResult r = puller.fetch();
  ASSERT_EQ(r.outcome, PullOutcome::downloaded) << r.message;
  EXPECT_EQ(r.http_status, 200);
  EXPECT_EQ(r.resumed_from, 0u);
  EXPECT_EQ(*read_file_bytes(r.bundle.string()), *read_file_bytes((dir_ / "www/content.bundle").string()));
  puller.forget_download();
  r = puller.fetch();
  EXPECT_EQ(r.outcome, PullOutcome::not_modified) << r.message;
  EXPECT_EQ(puller.next_delay_ms(), 0u);
}

TEST_F(HttpPull, TlsWithThePinnedCaOnly) {
  if (std::system("command -v openssl >/dev/null 2>&1") != 0) GTEST_SKIP() << "openssl not installed";
  ASSERT_TRUE(make_ca_and_server_cert("good")) << text_of(dir_ / "good/openssl.log");
  ASSERT_TRUE(make_ca_and_server_cert("other")) << text_of(dir_ / "other/openssl.log");
  NginxServer nginx(
      {dir_ / "nginx", dir_ / "www", 0, (dir_ / "good/server.pem").string(), (dir_ / "good/server.key").string()});
  ASSERT_TRUE(nginx.start()) << text_of(nginx.error_log());
  PullOptions wrong = options(nginx.url("/content.bundle"));
  wrong.pinned_ca_file = (dir_ / "other/ca.pem").string();
  PullResult r = HttpPuller(wrong).fetch();
  EXPECT_EQ(r.outcome, PullOutcome::failed);
  EXPECT_NE(r.message.find("certificate"), std::string::npos) << r.message;
  PullOptions pinned = options(nginx.url("/content.bundle"));
  pinned.pinned_ca_file = (dir_ / "good/ca.pem").string();
  r = HttpPuller(pinned).fetch();
  ASSERT_EQ(r.outcome, PullOutcome::downloaded) << r.message;
  EXPECT_EQ(fs::file_size(r.bundle), fs::file_size(dir_ / "www/content.bundle"));
}

}  // namespace
}  // namespace kiosk::update::testing
