#include "cli/cli.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "cli/version.hpp"

namespace kiosk::cli {
namespace {

// A parser's output and error texts, captured.
class Captured {
 public:
  Captured() : out_(open_memstream(&out_buf_, &out_size_)), err_(open_memstream(&err_buf_, &err_size_)) {}
  ~Captured() {
    std::fclose(out_);
    std::fclose(err_);
    std::free(out_buf_);
    std::free(err_buf_);
  }
  void attach(Parser& p) { p.set_streams(out_, err_); }
  std::string out() { return std::fflush(out_), std::string(out_buf_, out_size_); }
  std::string err() { return std::fflush(err_), std::string(err_buf_, err_size_); }

 private:
  char* out_buf_ = nullptr;
  char* err_buf_ = nullptr;
  std::size_t out_size_ = 0, err_size_ = 0;
  std::FILE* out_;
  std::FILE* err_;
};

struct Args {
  std::string map, out, source;
  bool fast = false;
  int every = 1;
  double scale = 1.0;
  std::uint64_t version = 0;
  std::vector<std::string> keys;
  std::optional<std::string> json;
};

class ParserTest : public ::testing::Test {
 protected:
  ParserTest() : cli("tool", "does a thing") {
    cli.option("--map", a.map, "MAP.blob", "the map").required();
    cli.option("-o,--out", a.out, "FILE", "where it goes");
    cli.alias("--output", "--out");
    cli.flag("--fast", a.fast, "no waiting");
    cli.option("--every", a.every, "N", "every N-th", 1, 1000);
    cli.option("--scale", a.scale, "S", "scale", 0.001);
    cli.option("--content-version", a.version, "N", "content version", std::uint64_t{1});
    cli.repeated("--key", a.keys, "PUB", "a key");
    cli.optional_value("--json", a.json, "FILE", "report");
    cli.positional("SOURCE", a.source, "the source").optional();
    io.attach(cli);
  }
  std::optional<int> parse(std::vector<std::string> args) { return cli.parse(args); }

  Args a;
  Parser cli;
  Captured io;
};

TEST_F(ParserTest, TakesValuesInBothSpellingsAndTypes) {
  EXPECT_EQ(parse({"--map", "m.blob", "--out=o.blob", "--every", "5", "--scale=0.5", "--content-version", "7", "--fast",
                   "src.toml"}),
            std::nullopt);
  EXPECT_EQ(a.map, "m.blob");
  EXPECT_EQ(a.out, "o.blob");
  EXPECT_EQ(a.every, 5);
  EXPECT_DOUBLE_EQ(a.scale, 0.5);
  EXPECT_EQ(a.version, 7u);
  EXPECT_TRUE(a.fast);
  EXPECT_EQ(a.source, "src.toml");
  EXPECT_TRUE(cli.given("--every"));
  EXPECT_TRUE(cli.given("-o"));
  EXPECT_FALSE(cli.given("--key"));
}

TEST_F(ParserTest, ShortNameAliasAndGlued) {
  EXPECT_EQ(parse({"--map", "m", "-oa.blob"}), std::nullopt);
  EXPECT_EQ(a.out, "a.blob");
  Args b;
  Parser p("t", "x");
  p.option("-o,--out", b.out, "FILE", "out");
  p.alias("--output", "--out");
  EXPECT_EQ(p.parse(std::vector<std::string>{"--output", "old.blob"}), std::nullopt);
  EXPECT_EQ(b.out, "old.blob");
  EXPECT_EQ(p.usage().find("--output"), std::string::npos);  // old spellings are not shown
}

TEST_F(ParserTest, RepeatedOptionCollectsEveryValueOthersRefuseTwice) {
  EXPECT_EQ(parse({"--map", "m", "--key", "a.pub", "--key=b.pub"}), std::nullopt);
  EXPECT_EQ(a.keys, (std::vector<std::string>{"a.pub", "b.pub"}));
  Args b;
  Parser p("t", "x");
  Captured c;
  p.option("--map", b.map, "M", "map");
  c.attach(p);
  EXPECT_EQ(p.parse(std::vector<std::string>{"--map", "a", "--map", "b"}), 2);
  EXPECT_NE(c.err().find("--map is given more than once"), std::string::npos);
}

TEST_F(ParserTest, OptionalValue) {
  EXPECT_EQ(parse({"--map", "m", "--json"}), std::nullopt);
  EXPECT_EQ(a.json, std::string());
  a.json.reset();
  Args b;
  Parser p("t", "x");
  p.optional_value("--json", b.json, "FILE", "r");
  p.flag("--fast", b.fast, "f");
  EXPECT_EQ(p.parse(std::vector<std::string>{"--json", "r.json", "--fast"}), std::nullopt);
  EXPECT_EQ(b.json, "r.json");
  Args c;
  Parser q("t", "x");
  q.optional_value("--json", c.json, "FILE", "r");
  q.flag("--fast", c.fast, "f");
  EXPECT_EQ(q.parse(std::vector<std::string>{"--json", "--fast"}), std::nullopt);
  EXPECT_EQ(c.json, std::string());
  EXPECT_TRUE(c.fast);
}

TEST_F(ParserTest, HelpGoesToStdoutAndExitsZero) {
  EXPECT_EQ(parse({"--help"}), 0);
  const std::string out = io.out();
  EXPECT_NE(out.find("usage: tool --map MAP.blob [OPTIONS] [SOURCE]"), std::string::npos) << out;
  EXPECT_NE(out.find("-o, --out FILE"), std::string::npos) << out;
  EXPECT_NE(out.find("--json [FILE]"), std::string::npos) << out;
  EXPECT_NE(out.find("(required)"), std::string::npos);
  EXPECT_NE(out.find("(repeatable)"), std::string::npos);
  EXPECT_TRUE(io.err().empty());
  EXPECT_EQ(parse({"-h"}), 0);  // also with required options missing
}

TEST_F(ParserTest, VersionNamesProjectAndFormats) {
  EXPECT_EQ(parse({"--version"}), 0);
  const std::string out = io.out();
  EXPECT_EQ(out.rfind(std::string("tool ") + project_version(), 0), 0u) << out;
  EXPECT_NE(out.find("blob container"), std::string::npos);
  EXPECT_NE(out.find("bundle"), std::string::npos);
}

TEST_F(ParserTest, UnknownOptionIsNamedExitTwo) {
  EXPECT_EQ(parse({"--map", "m", "--bogus"}), 2);
  EXPECT_NE(io.err().find("tool: unknown option '--bogus'"), std::string::npos) << io.err();
  EXPECT_NE(io.err().find("Try 'tool --help'"), std::string::npos);
}

TEST_F(ParserTest, MissingOrBadValuesAreNamed) {
  EXPECT_EQ(parse({"--map"}), 2);
  EXPECT_NE(io.err().find("--map needs a value (MAP.blob)"), std::string::npos) << io.err();
  EXPECT_EQ(parse({"--every", "1e3"}), 2);
  EXPECT_NE(io.err().find("--every: '1e3' is not a whole number"), std::string::npos) << io.err();
  EXPECT_EQ(parse({"--every", "0"}), 2);
  EXPECT_NE(io.err().find("--every: '0' is below 1"), std::string::npos);
  EXPECT_EQ(parse({"--content-version", "-1"}), 2);
  EXPECT_NE(io.err().find("--content-version: '-1' is not a whole number of 0 or more"), std::string::npos);
  EXPECT_EQ(parse({"--content-version", "0"}), 2);
  EXPECT_NE(io.err().find("--content-version: '0' is below 1"), std::string::npos);
  EXPECT_EQ(parse({"--scale", "nan"}), 2);
  EXPECT_EQ(parse({"--fast=yes"}), 2);
  EXPECT_NE(io.err().find("--fast takes no value"), std::string::npos);
}

TEST_F(ParserTest, RequiredAndExtraArguments) {
  EXPECT_EQ(parse({}), 2);
  EXPECT_NE(io.err().find("--map MAP.blob is required"), std::string::npos) << io.err();
  EXPECT_EQ(parse({"--map", "m", "a", "b"}), 2);
  EXPECT_NE(io.err().find("unexpected argument 'b'"), std::string::npos) << io.err();
}

TEST(Parser, PositionalsNegativeNumbersAndDoubleDash) {
  std::vector<std::string> files;
  std::string first;
  Parser p("t", "x");
  p.positional("FIRST", first, "f");
  p.positionals("FILE", files, "files", 1);
  EXPECT_EQ(p.parse(std::vector<std::string>{"-5", "--", "--odd", "b"}), std::nullopt);
  EXPECT_EQ(first, "-5");
  EXPECT_EQ(files, (std::vector<std::string>{"--odd", "b"}));
  Parser q("t", "x");
  Captured c;
  std::vector<std::string> none;
  std::string one;
  q.positional("FIRST", one, "f");
  q.positionals("FILE", none, "files", 1);
  c.attach(q);
  EXPECT_EQ(q.parse(std::vector<std::string>{"a"}), 2);
  EXPECT_NE(c.err().find("FILE is missing"), std::string::npos);
}

TEST(Parser, ChoiceAndCustomTake) {
  std::string variant = "all";
  double w = 0, h = 0;
  Parser p("t", "x");
  Captured c;
  p.choice("--variant", variant, {"full", "ik-only", "all"}, "which");
  p.option("--size", "WxH", "size", [&](const std::string& v) -> Status {
    const auto x = v.find('x');
    if (x == std::string::npos) return make_error("--size: '" + v + "' is not WxH");
    if (Status s = parse_into("--size", v.substr(0, x), w, 1.0); !s) return s;
    return parse_into("--size", v.substr(x + 1), h, 1.0);
  });
  c.attach(p);
  EXPECT_EQ(p.parse(std::vector<std::string>{"--variant", "ik-only", "--size", "640x480"}), std::nullopt);
  EXPECT_EQ(variant, "ik-only");
  EXPECT_DOUBLE_EQ(w, 640);
  EXPECT_DOUBLE_EQ(h, 480);
  Parser q("t", "x");
  q.choice("--variant", variant, {"full", "all"}, "which");
  q.set_streams(stdout, stderr);
  Captured d;
  d.attach(q);
  EXPECT_EQ(q.parse(std::vector<std::string>{"--variant", "bogus"}), 2);
  EXPECT_NE(d.err().find("--variant: 'bogus' is not one of full|all"), std::string::npos) << d.err();
}

TEST(Parser, Subcommands) {
  std::string file, key, out;
  bool json = false;
  Parser p("bundle", "bundles");
  Parser& info = p.command("info", "what a bundle holds");
  info.positional("FILE", file, "the bundle");
  info.flag("--json", json, "as JSON");
  Parser& keygen = p.command("keygen", "makes keys");
  keygen.option("-o,--out", out, "DIR", "where").required();
  Captured c;
  c.attach(p);
  EXPECT_EQ(p.parse(std::vector<std::string>{"info", "b.bundle", "--json"}), std::nullopt);
  EXPECT_EQ(p.command(), "info");
  EXPECT_EQ(file, "b.bundle");
  EXPECT_TRUE(json);
  EXPECT_TRUE(p.given("--json"));
  EXPECT_EQ(p.parse(std::vector<std::string>{"keygen", "--help"}), 0);
  EXPECT_NE(c.out().find("usage: bundle keygen --out DIR"), std::string::npos) << c.out();
}

TEST(Parser, SubcommandErrors) {
  Parser p("bundle", "bundles");
  std::string out;
  p.command("keygen", "makes keys").option("--out", out, "DIR", "where").required();
  Captured c;
  c.attach(p);
  EXPECT_EQ(p.parse(std::vector<std::string>{}), 2);
  EXPECT_NE(c.err().find("bundle: a command is needed"), std::string::npos) << c.err();
  EXPECT_EQ(p.parse(std::vector<std::string>{"bogus"}), 2);
  EXPECT_NE(c.err().find("unknown command 'bogus'"), std::string::npos);
  Parser q("bundle", "bundles");
  q.command("keygen", "makes keys").option("--out", out, "DIR", "where").required();
  Captured d;
  d.attach(q);
  EXPECT_EQ(q.parse(std::vector<std::string>{"keygen"}), 2);
  EXPECT_NE(d.err().find("bundle: --out DIR is required\nTry 'bundle keygen --help'."), std::string::npos) << d.err();
  EXPECT_EQ(q.parse(std::vector<std::string>{"--help"}), 0);
  EXPECT_NE(d.out().find("keygen"), std::string::npos);
}

TEST(Parser, FailAndUsageError) {
  Parser p("route", "x");
  Captured c;
  c.attach(p);
  EXPECT_EQ(p.fail("map.blob: truncated"), 1);
  EXPECT_EQ(c.err(), "route: map.blob: truncated\n");
  EXPECT_EQ(p.usage_error("--bvh takes no --map"), 2);
  EXPECT_NE(c.err().find("route: --bvh takes no --map\nTry 'route --help'."), std::string::npos);
}

}  // namespace
}  // namespace kiosk::cli
