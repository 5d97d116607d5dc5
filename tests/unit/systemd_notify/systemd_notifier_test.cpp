// SystemdNotifier speaks systemd's notify protocol to the socket $NOTIFY_SOCKET names: each call
// is one datagram, messages without text included (WATCHDOG=1, STOPPING=1: an empty text whose
// data() is null must not reach memcpy — UBSan stopped the appliance on every watchdog ping),
// text longer than a datagram is cut, and without the variable nothing is sent.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "hal/systemd_notify/systemd_notifier.hpp"

namespace kiosk::hal {
namespace {

class NotifySocket : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = "/tmp/notify-test-" + std::to_string(::getpid()) + ".sock";
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    ASSERT_GE(fd_, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    path_.copy(a.sun_path, sizeof a.sun_path - 1);
    ASSERT_EQ(::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
    ::setenv("NOTIFY_SOCKET", path_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("NOTIFY_SOCKET");
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  std::string next() {
    char buffer[1024];
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
    return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
  }
  std::string path_;
  int fd_ = -1;
};

TEST_F(NotifySocket, EachCallIsOneDatagram) {
  SystemdNotifier n;
  ASSERT_TRUE(n.connected());
  n.ready("attract");
  n.status("explain: library");
  n.watchdog();
  n.stopping();
  n.status({});
  EXPECT_EQ(next(), "READY=1\nSTATUS=attract");
  EXPECT_EQ(next(), "STATUS=explain: library");
  EXPECT_EQ(next(), "WATCHDOG=1");
  EXPECT_EQ(next(), "STOPPING=1");
  EXPECT_EQ(next(), "STATUS=");
  EXPECT_EQ(next(), "");
}

TEST_F(NotifySocket, LongTextIsCutToOneDatagram) {
  SystemdNotifier n;
  n.status(std::string(2000, 'x'));
  const auto got = next();
  EXPECT_EQ(got.size(), 512u);
  EXPECT_EQ(got.rfind("STATUS=xxx", 0), 0u);
}

TEST(SystemdNotifier, WithoutTheVariableNothingIsSent) {
  ::unsetenv("NOTIFY_SOCKET");
  SystemdNotifier n;
  EXPECT_FALSE(n.connected());
  n.watchdog();  // does nothing, does not crash
}

}  // namespace
}  // namespace kiosk::hal
