// The systemd contract without systemd (platform-notes §6): the test binds the NOTIFY_SOCKET
// datagram socket first, then runs the appliance in real time with a 1 s watchdog: READY=1
// comes after the first frame on screen, WATCHDOG=1 at least every half interval from completed ticks,
// STOPPING=1 at the end.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "run_appliance.hpp"

namespace kiosk::testing {
namespace {

struct Message {
  std::string text;
  double at_s = 0;
};

class NotifyListener {
 public:
  explicit NotifyListener(const std::string& path) : path_(path) {
    unlink(path.c_str());
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
    bound_ = bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    timeval tv{0, 100000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    thread_ = std::thread([this] { listen(); });
  }
  ~NotifyListener() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    close(fd_);
    unlink(path_.c_str());
  }
  bool bound() const { return bound_; }
  std::vector<Message> stop_and_take() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return messages_;
  }

 private:
  void listen() {
    const auto t0 = std::chrono::steady_clock::now();
    char buffer[1024];
    while (!stop_) {
      ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
      if (n > 0)
        messages_.push_back({std::string(buffer, static_cast<std::size_t>(n)),
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
    }
  }
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::vector<Message> messages_;
};

TEST(ApplianceNotify, ReadyAfterTheFirstFrameThenWatchdogPingsThenStopping) {
  const auto dir = scratch_dir("notify");
  const std::string socket_path = (dir / "notify.sock").string();
  NotifyListener listener(socket_path);
  ASSERT_TRUE(listener.bound());
  const ApplianceRun run =
      run_command("NOTIFY_SOCKET=" + socket_path + " WATCHDOG_USEC=1000000 " + kAppliance + " --board " + kSimBoard +
                  " --content " + kContent + " --scenario " + kScenarios + "/library-by-buttons.toml --seconds 4");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::vector<Message> messages = listener.stop_and_take();
  ASSERT_GE(messages.size(), 3u);
  EXPECT_EQ(messages.front().text.rfind("READY=1\nSTATUS=", 0), 0u) << messages.front().text;
  EXPECT_EQ(messages.back().text, "STOPPING=1");
  std::vector<double> pings;
  for (const Message& m : messages)
    if (m.text == "WATCHDOG=1") pings.push_back(m.at_s);
  // 4 s at one ping per 0.5 s: about 7; a loaded machine may drop ticks, never the pings'
  // cadence beyond the 1 s watchdog.
  ASSERT_GE(pings.size(), 4u);
  for (std::size_t i = 1; i < pings.size(); ++i) EXPECT_LT(pings[i] - pings[i - 1], 1.0) << "ping " << i;
}

// READY=1 waits for the display to say a frame is on screen (hal::Display::presentation_stats);
// the offscreen backend shows every finished frame, so READY comes after the first tick and
// the report's display section counts every tick's frame as shown, none missed, no outage.
TEST(ApplianceNotify, ReadyFollowsTheFirstFrameOnScreenAndTheReportCountsTheFrames) {
  const auto dir = scratch_dir("notify-shown");
  const std::string socket_path = (dir / "notify.sock").string();
  NotifyListener listener(socket_path);
  ASSERT_TRUE(listener.bound());
  const ApplianceRun run =
      run_command("NOTIFY_SOCKET=" + socket_path + " " + kAppliance + " --board " + kSimBoard + " --content " +
                  kContent + " --scenario " + kScenarios + "/library-by-buttons.toml --fast --seconds 1 --json " +
                  (dir / "report.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::vector<Message> messages = listener.stop_and_take();
  std::size_t readies = 0;
  for (const Message& m : messages) readies += m.text.rfind("READY=1", 0) == 0 ? 1 : 0;
  EXPECT_EQ(readies, 1u);
  const nlohmann::json report = read_json(dir / "report.json");
  ASSERT_FALSE(report.is_discarded());
  const nlohmann::json& display = report["display"];
  const auto ticks = report["ticks"].get<std::uint64_t>();
  EXPECT_EQ(display["frames_presented"].get<std::uint64_t>(), ticks);
  EXPECT_EQ(display["frames_shown"].get<std::uint64_t>(), ticks);
  EXPECT_EQ(display["flips_missed"].get<int>(), 0);
  EXPECT_EQ(display["outages"].get<int>(), 0);
  EXPECT_EQ(display["outage_s"].get<double>(), 0.0);
  const double shown_ms = display["first_shown_ms"].get<double>();
  EXPECT_GT(shown_ms, 0.0);
  ASSERT_TRUE(report["boot_ms"].contains("ready"));
  EXPECT_GE(report["boot_ms"]["ready"].get<double>(), shown_ms);
  EXPECT_GE(shown_ms, report["boot_ms"]["backends_runtime_renderer"].get<double>());
}

TEST(ApplianceNotify, RunsWithoutSystemd) {
  const ApplianceRun run =
      run_command("env -u NOTIFY_SOCKET " + kAppliance + " --board " + kSimBoard + " --content " + kContent +
                  " --scenario " + kScenarios + "/library-by-buttons.toml --fast --seconds 1");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

}  // namespace
}  // namespace kiosk::testing
