// A real nginx (Debian's nginx-light) for the HTTP tests: its own config, logs and pid file in a
// scratch folder, a free loopback port, optionally TLS with a given certificate, optionally a
// per-connection rate limit. Started and stopped by the test (SIGTERM: fast shutdown, open
// connections dropped mid-transfer).
#pragma once

#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace kiosk::update::testing {

inline int free_loopback_port() {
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

inline pid_t spawn_logged(const std::vector<std::string>& args, const std::filesystem::path& log) {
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

struct NginxOptions {
  std::filesystem::path dir;     // config, logs, temp files
  std::filesystem::path root;    // what it serves
  long rate_bytes_per_s = 0;     // 0: unlimited
  std::string certificate, key;  // PEM files: TLS when set
};

class NginxServer {
 public:
  static bool available() { return std::filesystem::exists("/usr/sbin/nginx"); }

  explicit NginxServer(NginxOptions o) : o_(std::move(o)), port_(free_loopback_port()) {
    namespace fs = std::filesystem;
    fs::create_directories(o_.dir / "tmp");
    const std::string tmp = (o_.dir / "tmp").string();
    std::ofstream conf(o_.dir / "nginx.conf");
    conf << "daemon off;\nworker_processes 1;\npid " << (o_.dir / "nginx.pid").string() << ";\n"
         << "error_log " << (o_.dir / "error.log").string() << ";\nevents { worker_connections 512; }\n"
         << "http {\n  access_log " << (o_.dir / "access.log").string() << ";\n";
    for (const char* t : {"client_body", "proxy", "fastcgi", "uwsgi", "scgi"})
      conf << "  " << t << "_temp_path " << tmp << ";\n";
    conf << "  server {\n    listen 127.0.0.1:" << port_ << (o_.certificate.empty() ? "" : " ssl") << ";\n";
    if (!o_.certificate.empty())
      conf << "    ssl_certificate " << o_.certificate << ";\n    ssl_certificate_key " << o_.key << ";\n";
    conf << "    root " << o_.root.string() << ";\n";
    if (o_.rate_bytes_per_s) conf << "    location / { limit_rate " << o_.rate_bytes_per_s << "; }\n";
    conf << "  }\n}\n";
  }
  ~NginxServer() { stop(); }

  int port() const { return port_; }
  std::string url(const std::string& path) const {
    return std::string(o_.certificate.empty() ? "http" : "https") + "://127.0.0.1:" + std::to_string(port_) + path;
  }
  std::filesystem::path access_log() const { return o_.dir / "access.log"; }
  std::filesystem::path error_log() const { return o_.dir / "error.log"; }

  // True once it accepts connections.
  bool start() {
    pid_ = spawn_logged({"/usr/sbin/nginx", "-p", o_.dir.string(), "-c", (o_.dir / "nginx.conf").string()},
                        o_.dir / "stdout.log");
    for (int i = 0; i < 100; ++i) {
      const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<std::uint16_t>(port_));
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      const bool up = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      ::close(fd);
      if (up) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  NginxOptions o_;
  int port_ = 0;
  pid_t pid_ = -1;
};

}  // namespace kiosk::update::testing
