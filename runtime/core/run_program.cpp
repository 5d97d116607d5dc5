#include "core/run_program.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string_view>

extern char** environ;

namespace kiosk {
namespace {

// posix_spawn's file actions, destroyed on every path out.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

std::string outcome(const std::string& name, int status, const std::string& log_path) {
  const std::string see = log_path.empty() ? "" : " (see " + log_path + ")";
  if (WIFEXITED(status)) return name + ": exited with status " + std::to_string(WEXITSTATUS(status)) + see;
  if (WIFSIGNALED(status)) return name + ": killed by signal " + std::to_string(WTERMSIG(status)) + see;
  return name + ": stopped" + see;
}

}  // namespace

Status run_program(const std::vector<std::string>& argv, const std::string& log_path) {
  if (argv.empty() || argv[0].empty()) return make_error("run_program: no program given");
  const std::string& name = argv[0];
  if (!program_available(name)) return make_error(name + ": not found");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  FileActions actions;
  posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (!log_path.empty()) {
    posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
  }
  pid_t pid = 0;
  if (int e = posix_spawnp(&pid, name.c_str(), actions.get(), nullptr, args.data(), environ); e != 0)
    return make_error(name + ": cannot start: " + std::strerror(e));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return make_error(name + ": cannot wait: " + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  return make_error(outcome(name, status, log_path));
}

bool program_available(const std::string& name) {
  if (name.empty()) return false;
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const auto colon = dirs.find(':');
    std::string dir(dirs.substr(0, colon));
    if (dir.empty()) dir = ".";
    if (::access((dir + "/" + name).c_str(), X_OK) == 0) return true;
    if (colon == std::string_view::npos) return false;
    dirs.remove_prefix(colon + 1);
  }
}

}  // namespace kiosk
