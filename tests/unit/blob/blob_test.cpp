// The blob container: what the writer lays out, and every corruption the reader must refuse.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>

#include "blob/hash.hpp"
#include "blob/reader.hpp"
#include "blob/strings.hpp"
#include "blob/writer.hpp"
#include "core/file_io.hpp"

namespace kiosk::blob {
namespace {

constexpr std::uint32_t kKind = fourcc("TEST");
constexpr std::uint32_t kFloats = fourcc("FLTS");
constexpr std::uint32_t kBytes = fourcc("BYTS");

struct Record {
  std::uint32_t id;
  float value;
};

std::vector<std::byte> make_blob() {
  BlobWriter writer(kKind);
  writer.set_content_version(42);
  writer.add_array(kFloats, std::vector<float>{1.0f, 2.0f, 3.0f});
  std::vector<std::byte> raw(100, std::byte{7});
  writer.add_section(kBytes, raw, raw.size());
  return writer.finish().value();
}

// Access to the header and table of a blob in a byte vector, for crafting corruptions.
BlobHeader& header_of(std::vector<std::byte>& b) { return *reinterpret_cast<BlobHeader*>(b.data()); }
SectionEntry& entry_of(std::vector<std::byte>& b, int i) {
  return reinterpret_cast<SectionEntry*>(b.data() + sizeof(BlobHeader))[i];
}
// After editing the header or table, makes the header hash right again so that the check under
// test is the one that fires.
void rehash(std::vector<std::byte>& b) {
  std::size_t table_end = sizeof(BlobHeader) + header_of(b).section_count * sizeof(SectionEntry);
  header_of(b).header_hash = hash_header_and_table(std::span(b).first(table_end));
}

std::string open_error(const std::vector<std::byte>& b, std::uint32_t kind = 0) {
  auto view = BlobView::open(b, "t.blob", kind);
  return view ? std::string() : view.error().message;
}

TEST(BlobWriter, LaysOutAlignedSectionsThatReadBack) {
  auto bytes = make_blob();
  auto view = BlobView::open(bytes, "t.blob", kKind);
  ASSERT_TRUE(view) << view.error().message;
  EXPECT_EQ(view->header().content_version, 42u);
  ASSERT_EQ(view->sections().size(), 2u);
  for (const auto& s : view->sections()) EXPECT_EQ(s.offset % kAlignment, 0u);
  auto floats = view->required_array<float>(kFloats);
  ASSERT_TRUE(floats);
  ASSERT_EQ(floats->size(), 3u);
  EXPECT_EQ((*floats)[2], 3.0f);
  EXPECT_EQ(bytes.size() % kAlignment, 0u);
}

TEST(BlobWriter, RefusesTheSameTagTwice) {
  BlobWriter writer(kKind);
  writer.add_array(kFloats, std::vector<float>{1});
  writer.add_array(kFloats, std::vector<float>{2});
  EXPECT_FALSE(writer.finish());
}

TEST(BlobWriter, EmptyBlobAndEmptySectionAreValid) {
  BlobWriter writer(kKind);
  writer.add_array(kFloats, std::vector<float>{});
  auto bytes = writer.finish().value();
  auto view = BlobView::open(bytes, "t.blob");
  ASSERT_TRUE(view) << view.error().message;
  EXPECT_TRUE(view->required_array<float>(kFloats)->empty());
}

TEST(BlobReader, RefusesTruncatedHeader) {
  auto b = make_blob();
  b.resize(40);
  EXPECT_NE(open_error(b).find("header: truncated"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesTruncatedBody) {
  auto b = make_blob();
  b.resize(b.size() - 64);
  EXPECT_NE(open_error(b).find("truncated: header says"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesBadMagic) {
  auto b = make_blob();
  b[0] = std::byte{'X'};
  EXPECT_NE(open_error(b).find("bad magic"), std::string::npos);
}

TEST(BlobReader, RefusesNewerMajorVersionWithClearMessage) {
  BlobWriter writer(kKind);
  writer.set_format_version(kFormatMajor + 1, 0);
  auto b = writer.finish().value();
  EXPECT_NE(open_error(b).find("is newer than this reader"), std::string::npos) << open_error(b);
}

TEST(BlobReader, AcceptsNewerMinorAndSkipsUnknownSections) {
  BlobWriter writer(kKind);
  writer.set_format_version(kFormatMajor, kFormatMinor + 3);
  writer.add_array(kFloats, std::vector<float>{1});
  writer.add_array(fourcc("NEW1"), std::vector<float>{5, 6});
  auto b = writer.finish().value();
  auto view = BlobView::open(b, "t.blob");
  ASSERT_TRUE(view) << view.error().message;
  EXPECT_TRUE(view->required_array<float>(kFloats));
}

TEST(BlobReader, RefusesHeaderHashMismatch) {
  auto b = make_blob();
  header_of(b).content_version = 43;  // not rehashed: an edit of the header shows
  EXPECT_NE(open_error(b).find("header hash mismatch"), std::string::npos);
}

TEST(BlobReader, RefusesTableBeyondTheFile) {
  auto b = make_blob();
  header_of(b).section_count = 1000;
  EXPECT_NE(open_error(b).find("section table out of bounds"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesAbsurdSectionCount) {
  auto b = make_blob();
  header_of(b).section_count = 0xffffffffu;
  EXPECT_NE(open_error(b).find("section count"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesSizeMismatchWithTrailingBytes) {
  auto b = make_blob();
  b.resize(b.size() + 64);
  EXPECT_NE(open_error(b).find("size mismatch"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesSectionHashMismatchNamingTheSection) {
  auto b = make_blob();
  b[entry_of(b, 1).offset + 5] = std::byte{8};
  EXPECT_EQ(open_error(b), "t.blob: section BYTS: hash mismatch");
}

TEST(BlobReader, RefusesMisalignedSection) {
  auto b = make_blob();
  entry_of(b, 0).offset += 4;
  rehash(b);
  EXPECT_NE(open_error(b).find("section FLTS: offset"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesSectionOutOfBounds) {
  auto b = make_blob();
  entry_of(b, 1).size = 1u << 30;
  rehash(b);
  EXPECT_NE(open_error(b).find("section BYTS: out of bounds"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesSizeThatWrapsAround) {
  auto b = make_blob();
  entry_of(b, 1).size = ~std::uint64_t{0} - 10;
  rehash(b);
  EXPECT_NE(open_error(b).find("out of bounds"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesSectionInsideTheTable) {
  auto b = make_blob();
  entry_of(b, 0).offset = 0;
  rehash(b);
  EXPECT_NE(open_error(b).find("out of bounds"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesOverlappingSections) {
  auto b = make_blob();
  entry_of(b, 1).offset = entry_of(b, 0).offset;
  rehash(b);
  EXPECT_NE(open_error(b).find("overlaps"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesDuplicateTags) {
  auto b = make_blob();
  entry_of(b, 1).tag = kFloats;
  rehash(b);
  EXPECT_NE(open_error(b).find("appears twice"), std::string::npos) << open_error(b);
}

TEST(BlobReader, RefusesWrongKind) {
  auto b = make_blob();
  EXPECT_NE(open_error(b, fourcc("MOTN")).find("expected 'MOTN'"), std::string::npos);
}

TEST(BlobReader, TypedArrayChecksRecordSizeAndCount) {
  auto b = make_blob();
  auto view = BlobView::open(b, "t.blob").value();
  auto records = view.required_array<Record>(kBytes);  // 100 bytes is not a multiple of 8
  ASSERT_FALSE(records);
  EXPECT_NE(records.error().message.find("section BYTS: size 100 is not a multiple"), std::string::npos);

  auto c = make_blob();
  entry_of(c, 0).element_count = 4;
  rehash(c);
  auto view_c = BlobView::open(c, "t.blob").value();
  auto floats = view_c.required_array<float>(kFloats);
  ASSERT_FALSE(floats);
  EXPECT_NE(floats.error().message.find("element count 4"), std::string::npos);
}

TEST(BlobReader, MissingSectionIsEmptyForArrayAndAnErrorForRequired) {
  auto b = make_blob();
  auto view = BlobView::open(b, "t.blob").value();
  EXPECT_TRUE(view.array<float>(fourcc("NONE"))->empty());
  auto missing = view.required_array<float>(fourcc("NONE"));
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "t.blob: section NONE: missing");
}

TEST(BlobReader, InspectReportsEveryBadSectionWithoutFailing) {
  auto b = make_blob();
  b[entry_of(b, 0).offset] = std::byte{1};
  b[entry_of(b, 1).offset] = std::byte{1};
  BlobReport report = inspect(b, "t.blob");
  ASSERT_TRUE(report.header_ok);
  ASSERT_EQ(report.sections.size(), 2u);
  EXPECT_FALSE(report.sections[0].hash_ok);
  EXPECT_FALSE(report.sections[1].hash_ok);
  EXPECT_EQ(report.problems.size(), 2u);
}

TEST(StringTable, SharesEqualStringsAndChecksBounds) {
  StringTableBuilder builder;
  auto a = builder.add("library");
  auto b = builder.add("図書館");
  EXPECT_EQ(builder.add("library"), a);
  std::span<const char> table(builder.bytes());
  EXPECT_EQ(string_at(table, a).value(), "library");
  EXPECT_EQ(string_at(table, b).value(), "図書館");
  EXPECT_FALSE(string_at(table, static_cast<std::uint32_t>(table.size())));
  std::vector<char> unterminated = {'a', 'b'};
  EXPECT_FALSE(string_at(unterminated, 0));
}

TEST(BlobFile, WriteFileReplacesAtomicallyAndMapsBack) {
  auto dir = std::filesystem::temp_directory_path() / ("blob_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string path = (dir / "t.blob").string();
  BlobWriter writer(kKind);
  writer.add_array(kFloats, std::vector<float>{9});
  ASSERT_TRUE(writer.write_file(path));
  auto mapped = MappedFile::open(path);
  ASSERT_TRUE(mapped);
  auto view = BlobView::open(mapped->bytes(), path);
  ASSERT_TRUE(view) << view.error().message;
  int files = 0;
  for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
  EXPECT_FALSE(writer.write_file((dir / "no-such-dir" / "t.blob").string()));
  std::filesystem::remove_all(dir);
}

// No byte outside every check: padding (no hash covers it) must be zero, reserved fields too.
TEST(BlobReader, RefusesNonZeroPaddingAndReservedFields) {
  auto padded = make_blob();
  const std::size_t table_end = sizeof(BlobHeader) + 2 * sizeof(SectionEntry);
  ASSERT_LT(table_end, entry_of(padded, 0).offset) << "the writer pads the table to 64 bytes";
  padded[table_end] = std::byte{1};
  EXPECT_EQ(open_error(padded), "t.blob: padding at byte " + std::to_string(table_end) + " is not zero");
  auto tail = make_blob();
  tail.back() = std::byte{1};  // after the last section (BYTS: 100 bytes, padded to 128)
  EXPECT_NE(open_error(tail).find("padding at byte"), std::string::npos);

  auto header = make_blob();
  header_of(header).reserved = 5;
  rehash(header);
  EXPECT_EQ(open_error(header), "t.blob: header: reserved field is 5, not zero");
  auto entry = make_blob();
  entry_of(entry, 1).reserved2 = 1;
  rehash(entry);
  EXPECT_EQ(open_error(entry), "t.blob: section BYTS: reserved fields are not zero");
}

TEST(BlobStrings, FindsTheFirstByteThatIsNotUtf8) {
  auto bad = [](std::string_view s) { return first_invalid_utf8(std::span(s.data(), s.size())); };
  using namespace std::literals;
  EXPECT_EQ(bad("Library\0図書館\0"sv), std::nullopt);
  EXPECT_EQ(bad("ab\xff"), 2u);
  EXPECT_EQ(bad("\xc0\xaf"), 0u);          // overlong '/'
  EXPECT_EQ(bad("x\xed\xa0\x80"), 1u);     // a UTF-16 surrogate
  EXPECT_EQ(bad("\xf4\x90\x80\x80"), 0u);  // over U+10FFFF
  EXPECT_EQ(bad("\xe5\x9b"), 0u);          // cut short
  const char table[] = "\xe5\x9b\xb3";     // 図
  EXPECT_TRUE(string_at(std::span(table, sizeof table), 0));
  EXPECT_FALSE(string_at(std::span(table, sizeof table), 1)) << "an offset inside a sequence";
}

}  // namespace
}  // namespace kiosk::blob
