// Every program of the build, run as an operator would: --help prints the usage on stdout and
// exits 0, --version names the project version and exits 0, an unknown option is named on
// stderr and exits 2 (runtime/cli/README.md).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/version.hpp"
#include "core/file_io.hpp"

namespace {

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

std::string read_all(const std::string& path) {
  auto text = kiosk::read_file_text(path, 1 << 20);
  return text ? *text : std::string();
}

// Runs `argv` with stdout and stderr each to a file, stdin from /dev/null.
Outcome run(const std::vector<std::string>& argv) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string out = dir + "/kiosk_cli_test_out." + std::to_string(::getpid());
  const std::string err = dir + "/kiosk_cli_test_err." + std::to_string(::getpid());
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (in < 0 || o < 0 || e < 0) ::_exit(127);
    ::dup2(in, 0), ::dup2(o, 1), ::dup2(e, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  Outcome r;
  int status = 0;
  if (pid > 0 && ::waitpid(pid, &status, 0) == pid && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = read_all(out);
  r.err = read_all(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

std::vector<std::string> programs() {
  std::vector<std::string> paths;
  std::string list = KIOSK_PROGRAMS;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    if (comma > start) paths.push_back(std::string(KIOSK_BIN_DIR) + "/" + list.substr(start, comma - start));
    start = comma + 1;
  }
  paths.push_back(std::string(KIOSK_SOURCE_DIR) + "/tools/speech/make_test_set.sh");
  return paths;
}

TEST(EveryProgram, TheListHoldsThemAll) {
  const std::string list = KIOSK_PROGRAMS;
  for (const char* name : {"blobtool", "bundle", "bvhinfo", "evaluate", "kinect2-probe", "listen", "mapc", "mgc",
                           "performer", "preview", "route", "speech_eval", "guide-appliance", "kiosk-update"})
    EXPECT_NE(list.find(name), std::string::npos) << name;
}

TEST(EveryProgram, HelpOnStdoutExitZero) {
  for (const std::string& p : programs()) {
    for (const char* flag : {"--help", "-h"}) {
      const Outcome r = run({p, flag});
      EXPECT_EQ(r.exit_code, 0) << p << " " << flag << "\n" << r.err;
      EXPECT_NE(r.out.find("usage: "), std::string::npos) << p << " " << flag << "\n" << r.out;
      EXPECT_EQ(r.err, "") << p;
    }
  }
}

TEST(EveryProgram, VersionNamesTheProjectVersion) {
  for (const std::string& p : programs()) {
    const Outcome r = run({p, "--version"});
    EXPECT_EQ(r.exit_code, 0) << p << "\n" << r.err;
    EXPECT_NE(r.out.find(kiosk::cli::project_version()), std::string::npos) << p << "\n" << r.out;
  }
}

TEST(EveryProgram, UnknownOptionIsNamedExitTwo) {
  for (const std::string& p : programs()) {
    const Outcome r = run({p, "--bogus-option"});
    EXPECT_EQ(r.exit_code, 2) << p << "\n" << r.err;
    EXPECT_NE(r.err.find("--bogus-option"), std::string::npos) << p << "\n" << r.err;
    EXPECT_EQ(r.out, "") << p;
  }
}

// Subcommands: help, and an unknown option after the command.
TEST(EveryProgram, SubcommandsFollowTheConvention) {
  const std::string bin = KIOSK_BIN_DIR;
  for (const auto& [program, command] : std::vector<std::pair<std::string, std::string>>{
           {"blobtool", "info"}, {"bundle", "create"}, {"kinect2-probe", "replay"}, {"kiosk-update", "status"}}) {
    const Outcome help = run({bin + "/" + program, command, "--help"});
    EXPECT_EQ(help.exit_code, 0) << program << " " << command;
    EXPECT_NE(help.out.find("usage: " + program + " " + command), std::string::npos) << help.out;
    const Outcome bogus = run({bin + "/" + program, command, "--bogus-option"});
    EXPECT_EQ(bogus.exit_code, 2) << program << " " << command;
    EXPECT_NE(bogus.err.find("unknown option '--bogus-option'"), std::string::npos) << bogus.err;
  }
}

// A value missing or refused: named, exit 2; a failure of the work: "program: file: what", exit 1.
TEST(EveryProgram, BadValueExitTwoFailureExitOne) {
  const std::string bin = KIOSK_BIN_DIR;
  Outcome r = run({bin + "/route", "--map"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--map needs a value"), std::string::npos) << r.err;
  r = run({bin + "/evaluate", "--motion", "m", "--map", "p", "--routes", "1e3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--routes: '1e3' is not a whole number"), std::string::npos) << r.err;
  r = run({bin + "/route", "--map", "/nonexistent/map.blob", "--to", "library"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("route: /nonexistent/map.blob: ", 0), 0u) << r.err;
}

}  // namespace
