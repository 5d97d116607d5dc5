// The bad-input corpus: every program fed what an acceptance run fed it (damaged blobs with
// their hashes re-sealed, folders, /dev/zero, FIFOs, truncated files, wrong numbers, outputs it
// cannot write) must fail with the exit code and the message in the table below — never crash,
// hang (each run has a 30 s timeout; a hang is exit 124), read without end, or take it silently.
// Where a command fails, an output it was given must keep its old contents.
//
// Damaged inputs are made here, at test time, from the default content (build/data).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <thread>

#include "blob/format.hpp"
#include "core/file_io.hpp"
#include "core/wav.hpp"
#include "damage.hpp"
#include "map/map_format.hpp"
#include "motion/motion_format.hpp"

namespace {

namespace fs = std::filesystem;
using kiosk::bad_input::DamagedBlob;
using kiosk::blob::fourcc;

const std::string kBin = KIOSK_BIN_DIR;
const std::string kData = std::string(KIOSK_BUILD_DIR) + "/data";
const std::string kSource = KIOSK_SOURCE_DIR;
const std::string kOld = "old contents\n";

struct Ran {
  int exit_code = -1;
  std::string output;
};

Ran run(const std::string& command) {
  FILE* pipe = popen(("timeout -k 5 30 " + command + " 2>&1 < /dev/null").c_str(), "r");
  Ran r;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The damaged inputs, made once for every case.
struct Inputs {
  std::string dir, fifo, folder, bvh, wav, truncated_wav, bvh_frames_wrong;
  std::string motion_negative_cost, motion_huge_cost, motion_reserved, map_not_utf8;
  std::string wrong_kind, renamed_section, absurd_count, padding_flipped, header_reserved;
  std::string content_not_utf8, content_negative_cost;  // folders for --content

  static Inputs& get() {
    static Inputs inputs = make();
    return inputs;
  }

 private:
  std::string at(const std::string& name) const { return dir + "/" + name; }

  static std::string first_take_bvh() {
    for (const auto& e : fs::directory_iterator(kData + "/capture"))
      if (e.path().string().ends_with("_guide.bvh")) return e.path().string();
    return {};
  }

  // A content folder: the default one with one blob swapped for a damaged one.
  std::string content_with(const std::string& name, const std::string& motion, const std::string& map) const {
    const std::string folder = at(name);
    fs::create_directories(folder);
    fs::copy_file(motion, folder + "/motion.blob", fs::copy_options::overwrite_existing);
    fs::copy_file(map, folder + "/map.blob", fs::copy_options::overwrite_existing);
    return folder;
  }

  static Inputs make() {
    Inputs in;
    in.dir = (fs::temp_directory_path() / ("bad_input_" + std::to_string(::getpid()))).string();
    fs::remove_all(in.dir);
    fs::create_directories(in.dir);
    in.fifo = in.at("fifo.toml");  // .toml: mapc picks its reader by the ending
    ::mkfifo(in.fifo.c_str(), 0600);
    in.folder = in.at("a_folder.wav");
    fs::create_directories(in.folder);
    in.bvh = first_take_bvh();
    make_audio(in);
    make_bvh(in);
    make_motion(in);
    make_map_and_containers(in);
    in.content_not_utf8 = in.content_with("content_not_utf8", kData + "/motion.blob", in.map_not_utf8);
    in.content_negative_cost = in.content_with("content_negative_cost", in.motion_negative_cost, kData + "/map.blob");
    return in;
  }

  static void make_audio(Inputs& in) {
    std::vector<std::int16_t> tone(16000);
    for (std::size_t i = 0; i < tone.size(); ++i) tone[i] = static_cast<std::int16_t>((i % 40) * 500 - 10000);
    in.wav = in.at("tone.wav");
    EXPECT_TRUE(kiosk::write_wav_atomic(in.wav, 16000, 1, tone));
    std::string bytes = slurp(in.wav);
    in.truncated_wav = in.at("truncated.wav");
    put(in.truncated_wav, bytes.substr(0, bytes.size() / 3));  // the header still says the whole second
  }

  // "Frames: 10" over every row of a real take.
  static void make_bvh(Inputs& in) {
    std::string text = slurp(in.bvh);
    const auto at = text.find("Frames:");
    const auto end = text.find('\n', at);
    text.replace(at, end - at, "Frames: 10");
    in.bvh_frames_wrong = in.at("frames_wrong.bvh");
    put(in.bvh_frames_wrong, text);
  }

  static void make_motion(Inputs& in) {
    using kiosk::motion::TransitionRecord;
    auto negative = DamagedBlob::read(kData + "/motion.blob");
    negative.records<TransitionRecord>(kiosk::motion::kTagGraphEdges)[0].distance_m = -1e30f;
    in.motion_negative_cost = in.at("negative_cost.blob");
    negative.reseal().write(in.motion_negative_cost);

    auto huge = DamagedBlob::read(kData + "/motion.blob");
    huge.records<TransitionRecord>(kiosk::motion::kTagGraphEdges)[0].distance_m = 3e38f;
    in.motion_huge_cost = in.at("huge_cost.blob");
    huge.reseal().write(in.motion_huge_cost);

    auto reserved = DamagedBlob::read(kData + "/motion.blob");
    reserved.records<kiosk::motion::MotionHeader>(kiosk::motion::kTagHeader)[0].reserved[3] = 7;
    in.motion_reserved = in.at("motion_reserved.blob");
    reserved.reseal().write(in.motion_reserved);
  }

  static void make_map_and_containers(Inputs& in) {
    auto map = DamagedBlob::read(kData + "/map.blob");
    auto strings = map.section(kiosk::map::kTagStrings);
    for (std::size_t i = 0; i < strings.size(); ++i)
      if (std::isalpha(std::to_integer<int>(strings[i]))) {
        strings[i] = std::byte{0xff};  // never valid in UTF-8
        break;
      }
    in.map_not_utf8 = in.at("not_utf8_map.blob");
    map.reseal().write(in.map_not_utf8);

    auto kind = DamagedBlob::read(kData + "/map.blob");
    kind.header().kind = fourcc("MOTN");
    in.wrong_kind = in.at("wrong_kind.blob");
    kind.reseal().write(in.wrong_kind);

    auto renamed = DamagedBlob::read(kData + "/motion.blob");
    renamed.entry(kiosk::motion::kTagTakes).tag = fourcc("TAKX");
    in.renamed_section = in.at("renamed_section.blob");
    renamed.reseal().write(in.renamed_section);

    auto count = DamagedBlob::read(kData + "/motion.blob");
    count.entry(kiosk::motion::kTagFrameFlags).element_count = 1'000'000'000'000ull;
    in.absurd_count = in.at("absurd_count.blob");
    count.reseal().write(in.absurd_count);

    auto padding = DamagedBlob::read(kData + "/map.blob");
    const std::size_t pad = padding.first_padding_byte();
    EXPECT_GT(pad, 0u) << "the default map.blob has padding between its sections";
    padding.bytes()[pad] = std::byte{1};  // no hash covers it: no re-seal needed
    in.padding_flipped = in.at("padding_flipped.blob");
    padding.write(in.padding_flipped);

    auto header = DamagedBlob::read(kData + "/map.blob");
    header.header().reserved = 1;
    in.header_reserved = in.at("header_reserved.blob");
    header.reseal().write(in.header_reserved);
  }
};

struct Case {
  std::string name;
  std::function<std::string(const Inputs&)> command;  // after build/bin/
  int exit_code;
  std::string message;                                   // a substring of stderr
  std::function<std::string(const Inputs&)> keeps = {};  // an output that must keep kOld
};

std::string motion() { return kData + "/motion.blob"; }
std::string map() { return kData + "/map.blob"; }
std::string appliance(const std::string& args) {
  return "guide-appliance --board " + kSource + "/board/sim/board.toml --fast --seconds 1 " + args;
}
std::string out(const Inputs& in, const std::string& name) { return in.dir + "/" + name; }

const std::vector<Case>& cases() {
  static const std::vector<Case> table = {
      // Crashes.
      {"appliance_map_name_not_utf8", [](const Inputs& in) { return appliance("--content " + in.content_not_utf8); }, 1,
       "is not UTF-8"},
      {"blobtool_map_name_not_utf8", [](const Inputs& in) { return "blobtool verify " + in.map_not_utf8; }, 1,
       "section STRS: byte"},
      {"listen_on_a_folder", [](const Inputs& in) { return "listen --map " + map() + " " + in.folder; }, 1,
       "not a regular file: it is a folder"},
      {"preview_unwritable_out",
       [](const Inputs& in) { return "preview --bvh " + in.bvh + " --out /proc/kiosk-preview"; }, 1,
       "/proc/kiosk-preview: cannot create the output folder"},
      {"bvhinfo_dev_zero", [](const Inputs&) { return std::string("bvhinfo /dev/zero"); }, 1,
       "/dev/zero: not a regular file: it is a character device"},
      {"listen_wav_dev_zero", [](const Inputs&) { return "listen --map " + map() + " /dev/zero"; }, 1,
       "/dev/zero: not a regular file"},
      {"listen_map_dev_zero", [](const Inputs& in) { return "listen --map /dev/zero " + in.wav; }, 1,
       "/dev/zero: not a regular file"},
      {"mgc_dev_zero", [](const Inputs& in) { return "mgc /dev/zero -o " + out(in, "m.blob"); }, 1,
       "/dev/zero: not a regular file"},
      {"performer_check_dev_zero", [](const Inputs&) { return std::string("performer --check /dev/zero"); }, 1,
       "/dev/zero: not a regular file"},
      {"appliance_board_dev_zero", [](const Inputs&) { return std::string("guide-appliance --board /dev/zero"); }, 1,
       "/dev/zero: not a regular file"},
      {"appliance_scenario_dev_zero",
       [](const Inputs&) { return appliance("--content " + kData + " --scenario /dev/zero"); }, 1,
       "/dev/zero: not a regular file"},
      // Hangs.
      {"evaluate_negative_cost",
       [](const Inputs& in) { return "evaluate --motion " + in.motion_negative_cost + " --map " + map(); }, 1,
       "section GEDG: record 0: distance"},
      {"evaluate_absurd_cost",
       [](const Inputs& in) { return "evaluate --motion " + in.motion_huge_cost + " --map " + map(); }, 1,
       "over its state's threshold"},
      {"preview_negative_cost",
       [](const Inputs& in) {
         return "preview --motion " + in.motion_negative_cost + " --map " + map() + " --to library --out " +
                out(in, "preview_neg");
       },
       1, "section GEDG: record 0: distance"},
      {"appliance_negative_cost", [](const Inputs& in) { return appliance("--content " + in.content_negative_cost); },
       1, "section GEDG: record 0: distance"},
      {"bvhinfo_fifo", [](const Inputs& in) { return "bvhinfo " + in.fifo; }, 1, "not a regular file: it is a FIFO"},
      {"mgc_fifo", [](const Inputs& in) { return "mgc " + in.fifo + " -o " + out(in, "m.blob"); }, 1, "it is a FIFO"},
      {"mapc_fifo", [](const Inputs& in) { return "mapc " + in.fifo + " -o " + out(in, "p.blob"); }, 1, "it is a FIFO"},
      {"blobtool_fifo", [](const Inputs& in) { return "blobtool verify " + in.fifo; }, 1, "it is a FIFO"},
      {"listen_fifo", [](const Inputs& in) { return "listen --map " + map() + " " + in.fifo; }, 1, "it is a FIFO"},
      {"appliance_board_fifo", [](const Inputs& in) { return "guide-appliance --board " + in.fifo; }, 1,
       "it is a FIFO"},
      // Silently taken.
      {"blobtool_wrong_kind", [](const Inputs& in) { return "blobtool verify " + in.wrong_kind; }, 1,
       "section MHDR: missing"},
      {"blobtool_renamed_section", [](const Inputs& in) { return "blobtool verify " + in.renamed_section; }, 1,
       "section TAKE: missing"},
      {"blobtool_absurd_count", [](const Inputs& in) { return "blobtool verify " + in.absurd_count; }, 1,
       "section FFLG: element count 1000000000000"},
      {"blobtool_negative_cost", [](const Inputs& in) { return "blobtool verify " + in.motion_negative_cost; }, 1,
       "section GEDG: record 0"},
      {"blobtool_padding_flipped", [](const Inputs& in) { return "blobtool verify " + in.padding_flipped; }, 1,
       "is not zero"},
      {"blobtool_header_reserved", [](const Inputs& in) { return "blobtool verify " + in.header_reserved; }, 1,
       "header: reserved field is 1"},
      {"blobtool_motion_reserved", [](const Inputs& in) { return "blobtool verify " + in.motion_reserved; }, 1,
       "section MHDR: reserved fields are not zero"},
      {"mgc_content_version_negative",
       [](const Inputs& in) {
         return "mgc " + kData + "/capture/dataset.toml -o " + out(in, "m.blob") + " --content-version -1";
       },
       2, "--content-version: '-1' is not a whole number of 0 or more"},
      {"mapc_content_version_overflow",
       [](const Inputs& in) {
         return "mapc " + kSource + "/data/maps/campus/map.toml -o " + out(in, "p.blob") +
                " --content-version 99999999999999999999999";
       },
       2, "--content-version: '99999999999999999999999' is out of range"},
      {"evaluate_routes_not_whole",
       [](const Inputs&) { return "evaluate --motion " + motion() + " --map " + map() + " --routes 1e3"; }, 2,
       "--routes: '1e3' is not a whole number"},
      {"mgc_negative_threshold",
       [](const Inputs& in) {
         return "mgc " + kData + "/capture/dataset.toml -o " + out(in, "m.blob") + " --threshold-m -0.5";
       },
       2, "--threshold-m: '-0.5' is below 0"},
      {"mgc_negative_threads",
       [](const Inputs& in) {
         return "mgc " + kData + "/capture/dataset.toml -o " + out(in, "m.blob") + " --threads -2";
       },
       2, "--threads: '-2' is below 0"},
      {"preview_negative_rate",
       [](const Inputs& in) {
         return "preview --motion " + motion() + " --map " + map() + " --to library --rate -160 --out " + out(in, "pr");
       },
       2, "--rate: '-160' is below 40"},
      {"preview_negative_every",
       [](const Inputs& in) { return "preview --bvh " + in.bvh + " --every -3 --out " + out(in, "pe"); }, 2,
       "--every: '-3' is below 1"},
      {"performer_negative_takes",
       [](const Inputs& in) { return "performer --out " + out(in, "perf") + " --takes -3"; }, 2,
       "--takes: '-3' is below 1"},
      {"performer_negative_fps", [](const Inputs& in) { return "performer --out " + out(in, "perf") + " --fps -30"; },
       2, "--fps: '-30' is below 10"},
      {"listen_truncated_wav", [](const Inputs& in) { return "listen --map " + map() + " " + in.truncated_wav; }, 1,
       "(truncated)"},
      {"bvhinfo_frames_disagree", [](const Inputs& in) { return "bvhinfo " + in.bvh_frames_wrong; }, 1,
       "Frames: says 10 but the file has"},
      // Outputs replaced although the command failed.
      {"mapc_bad_poster",
       [](const Inputs& in) {
         put(out(in, "kept_map.blob"), kOld);
         return "mapc " + kSource + "/data/maps/campus/map.toml -o " + out(in, "kept_map.blob") +
                " --poster /proc/nowhere/poster.png";
       },
       1, "/proc/nowhere/poster.png: folder /proc/nowhere", [](const Inputs& in) { return out(in, "kept_map.blob"); }},
      {"mapc_bad_report",
       [](const Inputs& in) {
         put(out(in, "kept_map2.blob"), kOld);
         return "mapc " + kSource + "/data/maps/campus/map.toml -o " + out(in, "kept_map2.blob") +
                " --json /proc/report.json";
       },
       1, "/proc/report.json: folder /proc is not writable",
       [](const Inputs& in) { return out(in, "kept_map2.blob"); }},
      {"mgc_bad_report",
       [](const Inputs& in) {
         put(out(in, "kept_motion.blob"), kOld);
         return "mgc " + kData + "/capture/dataset.toml -o " + out(in, "kept_motion.blob") +
                " --json /proc/nowhere/report.json";
       },
       1, "/proc/nowhere/report.json: folder /proc/nowhere",
       [](const Inputs& in) { return out(in, "kept_motion.blob"); }},
      {"appliance_bad_report",
       [](const Inputs&) { return appliance("--content " + kData + " --json /proc/nowhere/report.json"); }, 1,
       "/proc/nowhere/report.json: folder /proc/nowhere"},
      {"evaluate_bad_json",
       [](const Inputs&) {
         return "evaluate --motion " + motion() + " --map " + map() + " --json /proc/nowhere/e.json";
       },
       1, "/proc/nowhere/e.json: folder /proc/nowhere"},
      // evaluate's own.
      {"evaluate_bogus_variant",
       [](const Inputs&) { return "evaluate --motion " + motion() + " --map " + map() + " --variant bogus"; }, 2,
       "--variant: 'bogus' is not one of full|no-correction|ik-only|all"},
      {"evaluate_seed_not_a_number",
       [](const Inputs&) { return "evaluate --motion " + motion() + " --map " + map() + " --seed abc"; }, 2,
       "--seed: 'abc' is not a whole number"},
      {"evaluate_missing_file",
       [](const Inputs& in) { return "evaluate --motion " + out(in, "absent.blob") + " --map " + map(); }, 1,
       "absent.blob: cannot open"},
      // The encoder exec'd without a shell, and its failure is the preview's.
      {"preview_encoder_fails",
       [](const Inputs& in) {
         const std::string bin = out(in, "fakebin");
         fs::create_directories(bin);
         put(bin + "/ffmpeg", "#!/bin/sh\necho 'fake encoder: refusing' >&2\nexit 3\n");
         fs::permissions(bin + "/ffmpeg", fs::perms::owner_all);
         return "env PATH=" + bin + ":/usr/bin:/bin " + kBin + "/preview --bvh " + in.bvh +
                " --max-frames 2 --size 64x48 --out \"" + out(in, "it's a quote") + "\"";
       },
       1, "ffmpeg: exited with status 3"},
  };
  return table;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, FailsWithItsExitCodeAndMessage) {
  const Case& c = GetParam();
  const Inputs& in = Inputs::get();
  std::string command = c.command(in);
  if (!command.starts_with("env ")) command = kBin + "/" + command;
  const Ran r = run(command);
  EXPECT_EQ(r.exit_code, c.exit_code) << command << "\n" << r.output;
  EXPECT_NE(r.output.find(c.message), std::string::npos) << command << "\nexpected: " << c.message << "\n" << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  if (c.keeps) {
    EXPECT_EQ(slurp(c.keeps(in)), kOld) << c.keeps(in) << " was replaced by a failed command";
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

pid_t spawn(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0) << args[0];
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// The status, or nullopt (after SIGKILL) when it has not ended within `limit`.
std::optional<int> wait_for(pid_t pid, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return std::nullopt;
}

// While it boots (content checks, the planner's tables) the appliance stops on SIGTERM at
// once; it used to go on booting and only look at the stop request in the loop.
TEST(BadInputSignals, SigtermWhileBootingStopsTheApplianceAtOnce) {
  const pid_t pid =
      spawn({kBin + "/guide-appliance", "--board", kSource + "/board/sim/board.toml", "--content", kData, "--fast"});
  // 50 ms in, it is still booting (its first frame comes after about 350 ms on a quiet machine).
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, SIGTERM);
  const auto status = wait_for(pid, std::chrono::milliseconds(1500));
  ASSERT_TRUE(status.has_value()) << "still running 1.5 s after SIGTERM";
  EXPECT_TRUE(WIFSIGNALED(*status) && WTERMSIG(*status) == SIGTERM)
      << "ended by the signal's default action, not after finishing the boot (exit status "
      << (WIFEXITED(*status) ? WEXITSTATUS(*status) : -1) << ")";
}

std::set<std::string> names_in(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// A performer killed while it writes a new session leaves the old one whole: the takes go into
// a sibling folder swapped in at the end, never among the old takes.
TEST(BadInputOutputs, KilledPerformerLeavesTheOldSessionWhole) {
  const std::string dir = Inputs::get().dir + "/session";
  ASSERT_EQ(run(kBin + "/performer --out " + dir + " --takes 2 --seed 1").exit_code, 0);
  const std::set<std::string> old_names = names_in(dir);
  const std::string old_toml = slurp(dir + "/dataset.toml");
  const pid_t pid = spawn({kBin + "/performer", "--out", dir, "--takes", "15", "--seed", "2"});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, SIGKILL);
  const auto status = wait_for(pid, std::chrono::seconds(5));
  ASSERT_TRUE(status.has_value());
  if (WIFEXITED(*status)) GTEST_SKIP() << "performer finished within 0.3 s: nothing to interrupt";
  EXPECT_EQ(names_in(dir), old_names);
  EXPECT_EQ(slurp(dir + "/dataset.toml"), old_toml);
  // Replacing it afterwards works, and leaves only the new session.
  ASSERT_EQ(run(kBin + "/performer --out " + dir + " --takes 3 --seed 3").exit_code, 0);
  EXPECT_NE(slurp(dir + "/dataset.toml"), old_toml);
  int takes = 0;
  for (const std::string& name : names_in(dir)) takes += name.ends_with("_guide.bvh") ? 1 : 0;
  EXPECT_EQ(takes, 3) << "the old session's takes are gone, the new one's are all there";
}

TEST(BadInputOutputs, PerformerRefusesToReplaceAFolderThatIsNoSession) {
  const std::string dir = Inputs::get().dir + "/not_a_session";
  fs::create_directories(dir);
  put(dir + "/notes.txt", kOld);
  const Ran r = run(kBin + "/performer --out " + dir + " --takes 1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("holds no dataset.toml"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(dir + "/notes.txt"), kOld);
}

}  // namespace
