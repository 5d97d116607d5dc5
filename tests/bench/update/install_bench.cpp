// Verify + install of a 64 MB bundle: signature, streamed BLAKE2b of every blob while writing
// it into the slot, fsync, the runtime's validation of the blobs (every route planned), slot
// manifest, switch. The big bundles carry the default motion.blob grown by a section no reader
// knows (skipped by the motion reader, but hashed by the container and by the bundle).
//   BM_VerifyInstall/warm   the bundle in the page cache
//   BM_VerifyInstall/cold   the bundle's pages dropped first (posix_fadvise DONTNEED)
//   BM_InstallerMemoryPeak/N  `kiosk-update install` of an N MB bundle as a child: peak_hwm_MB
//                           is its VmHWM (every resident page, the blobs' mapped pages under
//                           validation included), sampled every 0.2 ms until it exits;
//                           maxrss_MB is wait4's ru_maxrss, an upper bound that also counts
//                           the forked copy of this process before the exec.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <cstring>
#include <map>
#include <thread>

#include "blob/reader.hpp"
#include "blob/writer.hpp"
#include "core/file_io.hpp"
#include "firmware/update/installer.hpp"
#include "update/bundle_writer.hpp"
#include "update/keys.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kiosk;
using namespace kiosk::update;

const fs::path kDir = fs::temp_directory_path() / ("bench_update." + std::to_string(::getpid()));
const fs::path kContent = fs::path(KIOSK_BUILD_DIR) / "data";

struct Setup {
  KeyPair keys = generate_key_pair();
  std::string bundle;
  std::uint64_t size = 0;
};

std::string padded_motion(std::uint64_t total_bytes) {
  auto original = read_file_bytes((kContent / "motion.blob").string());
  auto view = blob::BlobView::open(*original, "motion.blob");
  blob::BlobWriter w(view->header().kind);
  w.set_content_version(view->header().content_version);
  for (const auto& e : view->sections()) w.add_section(e.tag, *view->section(e.tag), e.element_count);
  std::vector<std::byte> pad(total_bytes - original->size());
  std::mt19937_64 rng(7);
  for (auto& b : pad) b = static_cast<std::byte>(rng());
  w.add_section(blob::fourcc("PADX"), pad, pad.size());
  const std::string out = (kDir / ("motion-" + std::to_string(total_bytes >> 20) + "mb.blob")).string();
  (void)w.write_file(out);
  return out;
}

std::string make_bundle(const KeyPair& keys, std::uint64_t megabytes) {
  BundleSpec spec;
  spec.content_version = 1;
  const std::string motion = padded_motion(megabytes << 20);
  spec.blobs = {{BlobKind::motion, motion}, {BlobKind::map, (kContent / "map.blob").string()}};
  spec.key = keys.secret_key;
  const std::string out = (kDir / ("content-" + std::to_string(megabytes) + "mb.bundle")).string();
  (void)write_bundle(spec, out);
  fs::remove(motion);
  return out;
}

const Setup& setup() {
  static const Setup s = [] {
    Setup s;
    fs::create_directories(kDir);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(kDir, ec);
    });
    s.bundle = make_bundle(s.keys, 64);
    s.size = fs::file_size(s.bundle);
    std::ofstream(kDir / "bundle.pub") << public_key_text(s.keys.public_key);
    return s;
  }();
  return s;
}

void drop_from_page_cache(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  ::fdatasync(fd);
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
  ::close(fd);
}

void BM_VerifyInstall(benchmark::State& state) {
  const Setup& s = setup();
  const bool cold = state.range(0) == 1;
  UpdateConfig config;
  config.trusted_keys = {s.keys.public_key};
  config.firmware_version = *parse_firmware_version("1.0");
  int round = 0;
  for (auto _ : state) {
    state.PauseTiming();
    config.data_dir = kDir / ("data" + std::to_string(round++));
    if (cold) drop_from_page_cache(s.bundle);
    else (void)read_file_bytes(s.bundle);  // warm
    state.ResumeTiming();
    auto done = install_bundle(config, s.bundle, "bench");
    if (!done) state.SkipWithError(done.error().message.c_str());
    state.PauseTiming();
    fs::remove_all(config.data_dir);
    state.ResumeTiming();
  }
  state.counters["bundle_MB"] = static_cast<double>(s.size) / (1 << 20);
  state.SetLabel(cold ? "cold" : "warm");
}
BENCHMARK(BM_VerifyInstall)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

long status_kb(const std::string& status_path, const char* field) {
  std::ifstream status(status_path);
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field, 0) == 0) return std::atol(line.c_str() + std::strlen(field));
  return -1;
}

// VmHWM of `pid` once it runs kiosk-update (before the exec it is a copy of this process).
long installer_hwm_kb(pid_t pid) {
  const std::string path = "/proc/" + std::to_string(pid) + "/status";
  std::ifstream status(path);
  std::string name;
  std::getline(status, name);
  return name.find("kiosk-update") == std::string::npos ? 0 : status_kb(path, "VmHWM:");
}

void BM_InstallerMemoryPeak(benchmark::State& state) {
  const Setup& s = setup();
  const auto megabytes = static_cast<std::uint64_t>(state.range(0));
  static std::map<std::uint64_t, std::string> bundles{{64, s.bundle}};
  if (!bundles.count(megabytes)) bundles[megabytes] = make_bundle(s.keys, megabytes);
  const std::string& bundle = bundles[megabytes];
  long hwm_kb = 0, maxrss_kb = 0, bench_rss_kb = 0;
  for (auto _ : state) {
    const std::string data = (kDir / "peak").string();
    bench_rss_kb = std::max(bench_rss_kb, status_kb("/proc/self/status", "VmRSS:"));
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl((std::string(KIOSK_BIN_DIR) + "/kiosk-update").c_str(), "kiosk-update", "install", bundle.c_str(),
              "--data", data.c_str(), "--key", (kDir / "bundle.pub").c_str(), "--firmware-version", "1.0", nullptr);
      ::_exit(127);
    }
    int status = 0;
    rusage usage{};
    // Sampled until it exits: the peak is during validation, milliseconds before the end
    // (manifest, state file, fsyncs), so the last samples hold it.
    while (::wait4(pid, &status, WNOHANG, &usage) == 0) {
      hwm_kb = std::max(hwm_kb, installer_hwm_kb(pid));
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) state.SkipWithError("kiosk-update install failed");
    maxrss_kb = std::max(maxrss_kb, usage.ru_maxrss);
    fs::remove_all(data);
  }
  state.counters["bundle_MB"] = static_cast<double>(fs::file_size(bundle)) / (1 << 20);
  state.counters["peak_hwm_MB"] = static_cast<double>(hwm_kb) / 1024;
  state.counters["maxrss_MB"] = static_cast<double>(maxrss_kb) / 1024;
  state.counters["bench_rss_MB"] = static_cast<double>(bench_rss_kb) / 1024;
}
BENCHMARK(BM_InstallerMemoryPeak)
    ->Arg(16)
    ->Arg(64)
    ->Arg(256)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
