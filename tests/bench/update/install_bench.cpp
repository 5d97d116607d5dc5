// Verify + install of a 64 MB bundle: signature, streamed BLAKE2b of every blob while writing
// it into the slot, fsync, the runtime's validation of the blobs (every route planned), slot
// manifest, switch. The 64 MB is the default motion.blob with a 62 MB section no reader knows
// (skipped by the motion reader, but hashed by the container and by the bundle).
//   BM_VerifyInstall/warm   the bundle in the page cache
//   BM_VerifyInstall/cold   the bundle's pages dropped first (posix_fadvise DONTNEED)
//   BM_InstallerMemoryPeak  kiosk-update install as a child: its VmHWM (all resident pages,
//                           the mapped blobs under validation included) and the largest
//                           RssAnon seen while it ran (sampled every 0.5 ms)
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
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
  const std::string out = (kDir / "motion-64mb.blob").string();
  (void)w.write_file(out);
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
    BundleSpec spec;
    spec.content_version = 1;
    spec.blobs = {{BlobKind::motion, padded_motion(64ull << 20)}, {BlobKind::map, (kContent / "map.blob").string()}};
    spec.key = s.keys.secret_key;
    s.bundle = (kDir / "content-64mb.bundle").string();
    (void)write_bundle(spec, s.bundle);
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

// VmHWM and RssAnon of `pid` once it runs kiosk-update (before exec it is a copy of this
// process, whose pages must not count; VmHWM belongs to the new image after exec).
struct Sample {
  long hwm_kb = 0, anon_kb = 0;
};
Sample sample(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  Sample s;
  bool ours = false;
  while (std::getline(status, line)) {
    if (line.rfind("Name:", 0) == 0) ours = line.find("kiosk-update") != std::string::npos;
    if (line.rfind("VmHWM:", 0) == 0) s.hwm_kb = std::atol(line.c_str() + 6);
    if (line.rfind("RssAnon:", 0) == 0) s.anon_kb = std::atol(line.c_str() + 8);
  }
  return ours ? s : Sample{};
}

void BM_InstallerMemoryPeak(benchmark::State& state) {
  const Setup& s = setup();
  const std::string bundle = state.range(0) == 64 ? s.bundle : [&] {
    BundleSpec spec;
    spec.content_version = 1;
    spec.blobs = {{BlobKind::motion, (kContent / "motion.blob").string()},
                  {BlobKind::map, (kContent / "map.blob").string()}};
    spec.key = s.keys.secret_key;
    const std::string out = (kDir / "content-small.bundle").string();
    (void)write_bundle(spec, out);
    return out;
  }();
  long max_rss_kb = 0, max_anon_kb = 0;
  for (auto _ : state) {
    const std::string data = (kDir / "peak").string();
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl((std::string(KIOSK_BIN_DIR) + "/kiosk-update").c_str(), "kiosk-update", "install", bundle.c_str(),
              "--data", data.c_str(), "--key", (kDir / "bundle.pub").c_str(), "--firmware-version", "1.0", nullptr);
      ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      const Sample s = sample(pid);
      max_rss_kb = std::max(max_rss_kb, s.hwm_kb);
      max_anon_kb = std::max(max_anon_kb, s.anon_kb);
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) state.SkipWithError("kiosk-update install failed");
    fs::remove_all(data);
  }
  state.counters["bundle_MB"] = static_cast<double>(fs::file_size(bundle)) / (1 << 20);
  state.counters["peak_rss_MB"] = static_cast<double>(max_rss_kb) / 1024;
  state.counters["peak_anon_MB"] = static_cast<double>(max_anon_kb) / 1024;
}
BENCHMARK(BM_InstallerMemoryPeak)->Arg(2)->Arg(64)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
