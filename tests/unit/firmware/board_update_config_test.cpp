// board.toml's [update] table: every key read, relative paths from the board file's folder,
// unknown keys and bad values refused naming the key, and the command line over it.
#include <gtest/gtest.h>

#include "firmware/appliance_update.hpp"
#include "firmware/board/board_config.hpp"

namespace kiosk::firmware {
namespace {

constexpr const char* kBoard = "[board]\nname = \"box\"\n[update]\n";

std::string error_of(const std::string& update_keys) {
  auto c = parse_board_config(std::string(kBoard) + update_keys, "/etc/kiosk/board.toml");
  return c ? std::string("(no error)") : c.error().message;
}

TEST(BoardUpdateConfig, EveryKeyIsRead) {
  auto c = parse_board_config(std::string(kBoard) +
                                  "data_dir = \"/data\"\ninbox = \"inbox\"\nusb = true\n"
                                  "url = \"https://cdn.example/kiosk/channel.bundle\"\nca = \"ca.pem\"\n"
                                  "interval_s = 60\nkeys = [\"a.pub\", \"/keys/b.pub\"]\nallow_rollback = true\n",
                              "/etc/kiosk/board.toml");
  ASSERT_TRUE(c) << c.error().message;
  const BoardUpdateConfig& u = c->update;
  EXPECT_EQ(u.data_dir, "/data");
  EXPECT_EQ(u.inbox, "/etc/kiosk/inbox");  // relative: from the board file's folder
  EXPECT_TRUE(u.usb);
  EXPECT_EQ(u.url, "https://cdn.example/kiosk/channel.bundle");
  EXPECT_EQ(u.ca, "/etc/kiosk/ca.pem");
  EXPECT_EQ(u.interval_s, 60);
  ASSERT_EQ(u.keys.size(), 2u);
  EXPECT_EQ(u.keys[0], "/etc/kiosk/a.pub");
  EXPECT_EQ(u.keys[1], "/keys/b.pub");
  EXPECT_TRUE(u.allow_rollback);
}

TEST(BoardUpdateConfig, AbsentMeansUpdatesOff) {
  auto c = parse_board_config("[board]\nname = \"box\"\n", "board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_TRUE(c->update.data_dir.empty());
  EXPECT_TRUE(c->update.keys.empty());
  EXPECT_FALSE(c->update.usb);
}

TEST(BoardUpdateConfig, SourcesWithoutADataDirUseTheSystemPath) {
  auto c = parse_board_config("[board]\nname = \"box\"\n[update]\ninbox = \"/inbox\"\n", "board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->update.data_dir, "/var/lib/guide-kiosk");
}

TEST(BoardUpdateConfig, BadKeysAndValuesAreRefusedNamingTheKey) {
  EXPECT_EQ(error_of("data_dir = \"/data\"\ninterval = 5\n"),
            "/etc/kiosk/board.toml:5: update.interval: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("data_dir = \"/data\"\nkeys = \"a.pub\"\n"),
            "/etc/kiosk/board.toml:5: update.keys: must be an array of strings");
  EXPECT_EQ(error_of("data_dir = \"/data\"\nkeys = [\"a.pub\", 3]\n"),
            "/etc/kiosk/board.toml:5: update.keys: must be an array of strings");
  EXPECT_NE(error_of("data_dir = \"/data\"\nurl = \"ftp://x/y\"\n").find("update.url: must start with http://"),
            std::string::npos);
  EXPECT_NE(error_of("data_dir = \"/data\"\ninterval_s = 0\n").find("update.interval_s: must be"), std::string::npos);
  EXPECT_EQ(error_of("data_dir = \"/data\"\nusb = \"yes\"\n"),
            "/etc/kiosk/board.toml:5: update.usb: must be true or false");
}

TEST(BoardUpdateConfig, TheCommandLineOverridesTheBoard) {
  BoardUpdateConfig board;
  board.data_dir = "/data";
  board.inbox = "/data/inbox";
  board.keys = {"/etc/a.pub"};
  board.url = "https://a/c.bundle";
  board.interval_s = 60;
  ApplianceUpdateOptions none;
  ApplianceUpdateOptions o = merged_update_options(board, none);
  EXPECT_EQ(o.data_dir, "/data");
  EXPECT_EQ(o.inbox, "/data/inbox");
  EXPECT_EQ(o.keys, std::vector<std::filesystem::path>{"/etc/a.pub"});
  EXPECT_EQ(o.channel_url, "https://a/c.bundle");
  EXPECT_EQ(o.http_interval_s, 60u);
  EXPECT_FALSE(o.usb);

  ApplianceUpdateOptions flags;
  flags.data_dir = "/tmp/d";
  flags.keys = {"/tmp/k1.pub", "/tmp/k2.pub"};
  flags.channel_url = "http://127.0.0.1/c.bundle";
  flags.http_interval_s = 5;
  flags.usb = true;
  o = merged_update_options(board, flags);
  EXPECT_EQ(o.data_dir, "/tmp/d");
  EXPECT_EQ(o.keys.size(), 2u);  // the list as a whole
  EXPECT_EQ(o.inbox, "/data/inbox");
  EXPECT_EQ(o.channel_url, "http://127.0.0.1/c.bundle");
  EXPECT_EQ(o.http_interval_s, 5u);
  EXPECT_TRUE(o.usb);
}

}  // namespace
}  // namespace kiosk::firmware
