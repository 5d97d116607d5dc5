// The one door for outside files, and the outputs replaced only when the whole command worked.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/file_io.hpp"
#include "core/run_program.hpp"
#include "core/wav.hpp"

namespace {

namespace fs = std::filesystem;

class FileIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("file_io_test_" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return dir_ + "/" + name; }
  static void put(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
  static std::string text(const std::string& path) { return *kiosk::read_file_text(path); }
  std::string dir_;
};

TEST_F(FileIo, ReadsARegularFileWithinTheLimit) {
  put(at("a.txt"), "hello");
  EXPECT_EQ(text(at("a.txt")), "hello");
  EXPECT_TRUE(kiosk::read_file_text(at("a.txt"), 5));
  auto over = kiosk::read_file_text(at("a.txt"), 4);
  ASSERT_FALSE(over);
  EXPECT_EQ(over.error().message, at("a.txt") + ": larger than the limit of 4 bytes");
}

TEST_F(FileIo, ReadsProcFilesWhoseSizeSaysZero) {
  auto r = kiosk::read_file_text("/proc/self/status", 1 << 20);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NE(r->find("Name:"), std::string::npos);
}

TEST_F(FileIo, RefusesFoldersDevicesAndFifosWithoutBlocking) {
  auto folder = kiosk::read_file_bytes(dir_);
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().message, dir_ + ": not a regular file: it is a folder");
  auto zero = kiosk::read_file_text("/dev/zero");
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().message, "/dev/zero: not a regular file: it is a character device");
  ASSERT_EQ(::mkfifo(at("fifo").c_str(), 0600), 0);
  auto fifo = kiosk::MappedFile::open(at("fifo"));  // would block in open() without O_NONBLOCK
  ASSERT_FALSE(fifo);
  EXPECT_EQ(fifo.error().message, at("fifo") + ": not a regular file: it is a FIFO");
  EXPECT_FALSE(kiosk::check_input_file(at("fifo"), 100));
  EXPECT_FALSE(kiosk::read_wav(at("fifo")));
}

TEST_F(FileIo, CheckOutputPathTriesTheFolderForReal) {
  EXPECT_TRUE(kiosk::check_output_path(at("out.json")));
  EXPECT_FALSE(kiosk::check_output_path(at("missing/out.json")));
  EXPECT_FALSE(kiosk::check_output_path(dir_));            // a folder cannot be replaced by a file
  auto proc = kiosk::check_output_path("/proc/out.json");  // root may "access" it, not create in it
  ASSERT_FALSE(proc);
  EXPECT_NE(proc.error().message.find("folder /proc is not writable"), std::string::npos) << proc.error().message;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 0) << "no probe left behind";
}

TEST_F(FileIo, StagedOutputsReplaceNothingUnlessCommitted) {
  put(at("a"), "old a");
  put(at("b"), "old b");
  {
    kiosk::StagedOutputs outputs;
    ASSERT_TRUE(outputs.stage(at("a"), std::string("new a")));
    EXPECT_FALSE(outputs.stage(at("missing/b"), std::string("new b")));
  }  // the command failed: destroyed uncommitted
  EXPECT_EQ(text(at("a")), "old a");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 2) << "temporaries removed";
  kiosk::StagedOutputs outputs;
  ASSERT_TRUE(outputs.stage(at("a"), std::string("new a")));
  ASSERT_TRUE(outputs.stage(at("b"), std::string("new b")));
  EXPECT_EQ(text(at("b")), "old b");
  ASSERT_TRUE(outputs.commit());
  EXPECT_EQ(text(at("a")), "new a");
  EXPECT_EQ(text(at("b")), "new b");
}

TEST_F(FileIo, ReplaceFolderSwapsAWholeFolderIn) {
  const std::string target = at("session");
  auto first = kiosk::staging_folder(target);
  ASSERT_TRUE(first);
  put(*first + "/one", "1");
  ASSERT_TRUE(kiosk::replace_folder(*first, target));  // did not exist: a rename
  auto second = kiosk::staging_folder(target);
  ASSERT_TRUE(second);
  put(*second + "/two", "2");
  EXPECT_TRUE(fs::exists(target + "/one"));
  ASSERT_TRUE(kiosk::replace_folder(*second, target));
  EXPECT_FALSE(fs::exists(target + "/one"));
  EXPECT_EQ(text(target + "/two"), "2");
  EXPECT_FALSE(fs::exists(*second)) << "the old contents are removed";
}

TEST_F(FileIo, TruncatedWavIsAnErrorNotSilence) {
  std::vector<std::int16_t> samples(1000, 1234);
  ASSERT_TRUE(kiosk::write_wav_atomic(at("a.wav"), 16000, 1, samples));
  auto bytes = *kiosk::read_file_bytes(at("a.wav"));
  EXPECT_TRUE(kiosk::parse_wav(bytes, "a.wav"));
  bytes.resize(bytes.size() - 100);
  auto cut = kiosk::parse_wav(bytes, "a.wav");
  ASSERT_FALSE(cut);
  EXPECT_EQ(cut.error().message,
            "a.wav: 'data' chunk at byte 36 says 2000 bytes but the file holds 1900 after its header (truncated)");
  // A streaming writer's "to the end" size is taken, as long as it ends on a whole frame.
  bytes[40] = bytes[41] = bytes[42] = bytes[43] = std::byte{0xff};
  auto streamed = kiosk::parse_wav(bytes, "a.wav");
  ASSERT_TRUE(streamed) << streamed.error().message;
  EXPECT_EQ(streamed->frames(), 950u);
  bytes.pop_back();
  EXPECT_FALSE(kiosk::parse_wav(bytes, "a.wav"));
}

TEST_F(FileIo, RunProgramPassesArgumentsWithoutAShell) {
  const std::string quoted = at("it's $HOME; a `file`");
  ASSERT_TRUE(kiosk::run_program({"touch", quoted}));
  EXPECT_TRUE(fs::exists(quoted));
  auto failed = kiosk::run_program({"sh", "-c", "exit 3"}, at("log"));
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().message, "sh: exited with status 3 (see " + at("log") + ")");
  auto missing = kiosk::run_program({"no-such-program-here"});
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "no-such-program-here: not found");
}

}  // namespace
