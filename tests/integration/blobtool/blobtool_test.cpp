// blobtool as an operator runs it: verify accepts an intact blob and refuses each corruption
// with one line naming the file, the section and the problem; info --json lists the sections.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "blob/writer.hpp"
#include "core/file_io.hpp"

namespace {

using kiosk::blob::BlobWriter;
using kiosk::blob::fourcc;

struct Run {
  int exit_code;
  std::string output;
};

Run run(const std::string& args) {
  std::string command = std::string(KIOSK_BIN_DIR) + "/blobtool " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

class BlobtoolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("blobtool_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    BlobWriter writer(fourcc("MOTN"));
    writer.set_content_version(7);
    writer.add_array(fourcc("FRMS"), std::vector<float>(1000, 0.5f));
    writer.add_array(fourcc("SKEL"), std::vector<int>{-1, 0, 1});
    bytes_ = writer.finish().value();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::vector<std::byte>& bytes) {
    std::string path = (dir_ / name).string();
    EXPECT_TRUE(kiosk::write_file_atomic(path, std::span<const std::byte>(bytes)));
    return path;
  }

  // Flips a byte inside the second section (SKEL), wherever the writer put it.
  std::vector<std::byte> with_skel_byte_flipped() const {
    auto bad = bytes_;
    const auto* table =
        reinterpret_cast<const kiosk::blob::SectionEntry*>(bad.data() + sizeof(kiosk::blob::BlobHeader));
    bad[table[1].offset + 1] ^= std::byte{1};
    return bad;
  }

  std::filesystem::path dir_;
  std::vector<std::byte> bytes_;
};

// verify opens the blob with the runtime's reader for its kind: the default content passes, and
// an intact container of garbage sections (a kind the runtime reads, sections it does not) does not.
TEST_F(BlobtoolTest, VerifyAcceptsTheDefaultContent) {
  for (const char* blob : {"/data/map.blob", "/data/motion.blob"}) {
    auto r = run(std::string("verify ") + KIOSK_BUILD_DIR + blob);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, "");
  }
}

TEST_F(BlobtoolTest, VerifyRunsTheRuntimeValidationOnAnIntactContainer) {
  auto r = run("verify " + write("ok.blob", bytes_));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("section MHDR: missing"), std::string::npos) << r.output;
}

TEST_F(BlobtoolTest, VerifyNamesTheSectionOfAFlippedByte) {
  auto bad = with_skel_byte_flipped();
  std::string path = write("flipped.blob", bad);
  auto r = run("verify " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.output, "blobtool: " + path + ": section SKEL: hash mismatch\n");
}

TEST_F(BlobtoolTest, VerifyRefusesTruncationAndBadMagic) {
  auto truncated = bytes_;
  truncated.resize(truncated.size() / 2);
  auto r = run("verify " + write("truncated.blob", truncated));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("header: truncated"), std::string::npos) << r.output;

  auto magic = bytes_;
  magic[1] = std::byte{'?'};
  r = run("verify " + write("magic.blob", magic));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("bad magic"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line";
}

TEST_F(BlobtoolTest, VerifyRefusesAMissingFile) {
  auto r = run("verify " + (dir_ / "absent.blob").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("absent.blob"), std::string::npos);
}

TEST_F(BlobtoolTest, InfoJsonListsSectionsWithTheirHashState) {
  auto bad = with_skel_byte_flipped();
  auto r = run("info " + write("info.blob", bad) + " --json");
  EXPECT_EQ(r.exit_code, 1);
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["kind"], "MOTN");
  EXPECT_EQ(j["content_version"], 7);
  ASSERT_EQ(j["sections"].size(), 2u);
  EXPECT_EQ(j["sections"][0]["tag"], "FRMS");
  EXPECT_TRUE(j["sections"][0]["hash_ok"]);
  EXPECT_FALSE(j["sections"][1]["hash_ok"]);
  EXPECT_FALSE(j["intact"]);
}

}  // namespace
