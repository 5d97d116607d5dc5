// tools/bundle from the shell: keygen (secret 0600), create (refuses broken blobs), info --json,
// verify (0 only intact + trusted key), one-line errors, exit 2 on usage.
#include "map/map_format.hpp"
#include "update_fixture.hpp"

namespace kiosk::update::testing {
namespace {

class BundleTool : public UpdateFixture {
 protected:
  int bundle_tool(const std::string& args, std::string* out) {
    const std::string log = (dir_ / "bundle.log").string();
    const int rc = std::system((std::string(KIOSK_BIN_DIR) + "/bundle " + args + " >'" + log + "' 2>&1").c_str());
    *out = text_of(log);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  std::string d(const std::string& rel) const { return "'" + (dir_ / rel).string() + "'"; }
  std::string content(const char* name) const { return "'" + (default_content() / name).string() + "'"; }
};

TEST_F(BundleTool, KeygenCreateInfoVerify) {
  std::string out;
  ASSERT_EQ(bundle_tool("keygen --out " + d("k1"), &out), 0) << out;
  ASSERT_EQ(bundle_tool("keygen --out " + d("k2"), &out), 0) << out;
  EXPECT_EQ(fs::status(dir_ / "k1/bundle.key").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(bundle_tool("keygen --out " + d("k1"), &out), 1) << out;  // never overwrites
  const std::string create = "create --map " + content("map.blob") + " --motion " + content("motion.blob") +
                             " --content-version 4 --min-firmware 1.2 --key " + d("k1/bundle.key") + " -o " +
                             d("c.bundle");
  ASSERT_EQ(bundle_tool(create, &out), 0) << out;
  ASSERT_EQ(bundle_tool("info " + d("c.bundle") + " --json", &out), 0) << out;
  EXPECT_NE(out.find("\"content_version\": 4"), std::string::npos) << out;
  EXPECT_NE(out.find("\"min_firmware\": \"1.2\""), std::string::npos) << out;
  ASSERT_EQ(bundle_tool("verify " + d("c.bundle") + " --key " + d("k1/bundle.pub"), &out), 0) << out;
  EXPECT_NE(out.find("intact, signed by key"), std::string::npos) << out;
  EXPECT_EQ(
      bundle_tool("verify " + d("c.bundle") + " --key " + d("k2/bundle.pub") + " --key " + d("k1/bundle.pub"), &out),
      0);
  EXPECT_EQ(bundle_tool("verify " + d("c.bundle") + " --key " + d("k2/bundle.pub"), &out), 1);
  EXPECT_EQ(out.rfind("bundle: " + (dir_ / "c.bundle").string() + ": signature does not match", 0), 0u) << out;
  auto bytes = *read_file_bytes((dir_ / "c.bundle").string());
  bytes[bytes.size() - 10] ^= std::byte{4};
  ASSERT_TRUE(write_file_atomic((dir_ / "t.bundle").string(), bytes));
  EXPECT_EQ(bundle_tool("verify " + d("t.bundle") + " --key " + d("k1/bundle.pub"), &out), 1);
  EXPECT_NE(out.find("hash mismatch"), std::string::npos) << out;
}

TEST_F(BundleTool, CreateRefusesBlobsTheBoxWouldRefuse) {
  std::string out;
  ASSERT_EQ(bundle_tool("keygen --out " + d("k"), &out), 0) << out;
  const std::string bad =
      damaged("map.blob", map::kTagEdges, edit_record<map::EdgeRecord>(0, [](auto& e) { e.to = 1u << 30; }));
  EXPECT_EQ(bundle_tool("create --map '" + bad + "' --motion " + content("motion.blob") +
                            " --content-version 2 --key " + d("k/bundle.key") + " -o " + d("x.bundle"),
                        &out),
            1);
  EXPECT_NE(out.find("EDGE"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir_ / "x.bundle"));
  EXPECT_EQ(
      bundle_tool("create --map " + content("map.blob") + " --motion " + content("motion.blob") + " --poster " +
                      content("map.blob") + " --content-version 2 --key " + d("k/bundle.key") + " -o " + d("x.bundle"),
                  &out),
      1);
  EXPECT_NE(out.find("not a PNG image"), std::string::npos) << out;
}

TEST_F(BundleTool, UsageAndHelp) {
  std::string out;
  EXPECT_EQ(bundle_tool("", &out), 2);
  EXPECT_EQ(bundle_tool("frobnicate", &out), 2);
  EXPECT_EQ(bundle_tool("create --map x", &out), 2);
  EXPECT_EQ(bundle_tool("verify x.bundle", &out), 2);
  EXPECT_EQ(bundle_tool("--help", &out), 0);
  EXPECT_NE(out.find("verify"), std::string::npos) << out;
  EXPECT_EQ(bundle_tool("verify --help", &out), 0);
  EXPECT_NE(out.find("usage: bundle verify --key PUBLIC FILE"), std::string::npos) << out;
  EXPECT_EQ(bundle_tool("--version", &out), 0);
  EXPECT_NE(out.find("content bundle 1"), std::string::npos) << out;
  EXPECT_EQ(bundle_tool("create --version 3", &out), 2);  // the old --content-version: the others missing
  EXPECT_NE(out.find("is required"), std::string::npos) << out;
  EXPECT_EQ(bundle_tool("info " + d("missing.bundle"), &out), 1);
  EXPECT_EQ(out.rfind("bundle: " + (dir_ / "missing.bundle").string() + ": ", 0), 0u) << out;
}

}  // namespace
}  // namespace kiosk::update::testing
