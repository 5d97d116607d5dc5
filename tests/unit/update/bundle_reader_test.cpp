#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/file_io.hpp"
#include "update/bundle_reader.hpp"
#include "update/bundle_writer.hpp"
#include "update/keys.hpp"

namespace kiosk::update {
namespace {

namespace fs = std::filesystem;

class BundleReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bundle_reader_test." + std::to_string(::getpid()));
    fs::create_directories(dir_);
    keys_ = generate_key_pair();
    other_ = generate_key_pair();
    motion_ = write_random("motion.bin", 9000, 1);
    map_ = write_random("map.bin", 5000, 2);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write_random(const std::string& name, std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::string bytes(n, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  std::string make(std::optional<SecretKey> key, std::uint64_t version = 3) {
    BundleSpec spec;
    spec.content_version = version;
    spec.blobs = {{BlobKind::motion, motion_}, {BlobKind::map, map_}};
    spec.key = key;
    const std::string out = (dir_ / ("b" + std::to_string(counter_++) + ".bundle")).string();
    auto m = write_bundle(spec, out);
    EXPECT_TRUE(m) << (m ? "" : m.error().message);
    return out;
  }

  std::vector<std::byte> bytes_of(const std::string& path) { return *read_file_bytes(path); }

  // Open + hash every blob: the whole verdict on a bundle's bytes.
  Status check(std::span<const std::byte> bytes, std::span<const PublicKey> keys) {
    auto r = BundleReader::open(std::make_unique<MemorySource>(bytes, "mem.bundle"), keys);
    if (!r) return r.error();
    return r->verify_blobs();
  }

  fs::path dir_;
  KeyPair keys_, other_;
  std::string motion_, map_;
  int counter_ = 0;
};

TEST_F(BundleReaderTest, StreamsEachBlobBackExactly) {
  const std::string path = make(keys_.secret_key);
  const PublicKey trusted[] = {keys_.public_key};
  auto r = BundleReader::open_file(path, trusted);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r->summary().signed_by_trusted_key);
  EXPECT_EQ(r->manifest().content_version, 3u);
  for (std::size_t i = 0; i < 2; ++i) {
    std::vector<std::byte> got;
    ASSERT_TRUE(r->stream_blob(i, [&](std::span<const std::byte> c) {
      got.insert(got.end(), c.begin(), c.end());
      return Status{};
    }));
    EXPECT_EQ(got, bytes_of(i == 0 ? motion_ : map_));
    EXPECT_EQ(r->manifest().blobs[i].offset % kBlobAlignment, 0u);
  }
}

TEST_F(BundleReaderTest, AcceptsAnyOfSeveralTrustedKeys) {
  const auto bytes = bytes_of(make(keys_.secret_key));
  const PublicKey rotated[] = {other_.public_key, keys_.public_key};
  EXPECT_TRUE(check(bytes, rotated));
  const PublicKey wrong[] = {other_.public_key};
  const Status s = check(bytes, wrong);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("signature does not match any trusted key"), std::string::npos);
  EXPECT_FALSE(check(bytes, {}));
}

TEST_F(BundleReaderTest, RefusesAnUnsignedBundle) {
  const auto bytes = bytes_of(make(std::nullopt));
  const PublicKey trusted[] = {keys_.public_key};
  const Status s = check(bytes, trusted);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("not signed"), std::string::npos);
}

TEST_F(BundleReaderTest, EveryFlippedByteIsCaught) {
  const auto good = bytes_of(make(keys_.secret_key));
  const PublicKey trusted[] = {keys_.public_key};
  ASSERT_TRUE(check(good, trusted));
  // Every byte of header, manifest, signature and padding; every 97th byte of the blobs
  // (and the padding between them, which must be zero).
  auto r = BundleReader::open(std::make_unique<MemorySource>(good, "g"), trusted);
  const std::size_t payload = r->summary().header.payload_offset;
  for (std::size_t i = 0; i < good.size(); i += i < payload ? 1 : 97) {
    auto bad = good;
    bad[i] ^= std::byte{0x20};
    const Status s = check(bad, trusted);
    EXPECT_FALSE(s) << "byte " << i << " flipped and accepted";
  }
  const ManifestBlob& first = r->manifest().blobs[0];
  for (std::size_t i = first.offset + first.size; i < r->manifest().blobs[1].offset; ++i) {
    auto bad = good;
    bad[i] = std::byte{1};
    EXPECT_FALSE(check(bad, trusted)) << "padding byte " << i;
  }
}

TEST_F(BundleReaderTest, TruncatedAtEvery4KiBBoundaryIsRefused) {
  const auto good = bytes_of(make(keys_.secret_key));
  const PublicKey trusted[] = {keys_.public_key};
  std::vector<std::size_t> cuts = {0, 1, 31, 32, 100, good.size() - 1};
  for (std::size_t c = 4096; c < good.size(); c += 4096) cuts.push_back(c);
  for (std::size_t cut : cuts) {
    const Status s = check(std::span(good).first(cut), trusted);
    ASSERT_FALSE(s) << "cut at " << cut;
    EXPECT_NE(s.error().message.find("truncated"), std::string::npos) << cut << ": " << s.error().message;
  }
  auto longer = good;
  longer.push_back(std::byte{0});
  EXPECT_FALSE(check(longer, trusted));
}

TEST_F(BundleReaderTest, InspectReadsTheManifestWithoutAKey) {
  const auto bytes = bytes_of(make(keys_.secret_key, 12));
  auto r = BundleReader::inspect(std::make_unique<MemorySource>(bytes, "m"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->summary().signed_by_trusted_key);
  EXPECT_EQ(r->manifest().content_version, 12u);
}

TEST_F(BundleReaderTest, KeyFilesRoundTripAndTheSecretIsPrivate) {
  ASSERT_TRUE(write_key_pair((dir_ / "keys").string(), keys_));
  EXPECT_EQ(fs::status(dir_ / "keys/bundle.key").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  auto pub = read_public_key((dir_ / "keys/bundle.pub").string());
  auto sec = read_secret_key((dir_ / "keys/bundle.key").string());
  ASSERT_TRUE(pub && sec);
  EXPECT_EQ(*pub, keys_.public_key);
  EXPECT_EQ(*sec, keys_.secret_key);
  EXPECT_FALSE(write_key_pair((dir_ / "keys").string(), other_));  // never overwrites a key
  EXPECT_FALSE(read_public_key((dir_ / "keys/bundle.key").string()));
}

// Writes the fuzz seeds (tests/fuzz/bundle/seeds) when KIOSK_WRITE_BUNDLE_SEEDS names a folder:
// a signed and an unsigned bundle with small blobs, and a bare manifest.
TEST_F(BundleReaderTest, WritesFuzzSeedsOnRequest) {
  const char* out = std::getenv("KIOSK_WRITE_BUNDLE_SEEDS");
  if (!out) GTEST_SKIP() << "set KIOSK_WRITE_BUNDLE_SEEDS=DIR to regenerate the fuzz seeds";
  motion_ = write_random("m.bin", 300, 3);
  map_ = write_random("p.bin", 200, 4);
  fs::copy_file(make(keys_.secret_key), fs::path(out) / "signed.bundle", fs::copy_options::overwrite_existing);
  fs::copy_file(make(std::nullopt), fs::path(out) / "unsigned.bundle", fs::copy_options::overwrite_existing);
  auto r = BundleReader::inspect(std::make_unique<MemorySource>(bytes_of(make(keys_.secret_key)), "m"));
  ASSERT_TRUE(r);
  std::ofstream(fs::path(out) / "manifest.txt") << r->summary().manifest_text;
}

}  // namespace
}  // namespace kiosk::update
