// The one command-line parser of every program (tools/*, guide-appliance, kiosk-update), so they
// all behave alike (README "Command-line convention"):
//   --help/-h   usage on stdout, exit 0          --version   project and blob format versions, exit 0
//   an unknown option, a missing or bad value: "PROGRAM: what" + a hint on stderr, exit 2
// Options: flags, options with a value (`--x V`, `--x=V`, `-x V`), repeated options, options
// whose value may be left out (`--json [FILE]`), positionals and subcommands. Numbers go through
// core/number_text.hpp with the range given here, so "1e3", "abc" and "-1" are refused naming the
// option. The usage text is generated from the declarations.
//
//   kiosk::cli::Parser cli("route", "finds a route on a map blob and prints its legs");
//   cli.option("--map", args.map, "MAP.blob", "the map").required();
//   cli.option("--every", args.every, "N", "every N-th frame", 1, 1000);
//   if (auto exit = cli.parse(argc, argv)) return *exit;
//   ... on a failure: return cli.fail(error.message);   // "route: map.blob: what", exit 1
#pragma once

#include <concepts>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/number_text.hpp"
#include "core/result.hpp"

namespace kiosk::cli {

// Exit codes of the convention.
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// Takes an option's (or positional's) text; an error says what is wrong, naming the option.
using Take = std::function<Status(const std::string& value)>;

class Parser {
 public:
  Parser(std::string program, std::string summary);
  ~Parser();
  Parser(const Parser&) = delete;
  Parser& operator=(const Parser&) = delete;

  // Declarations. `names`: "--out" or "-o,--out". Each writes the caller's variable when parsed
  // and returns *this, so `.required()` can follow; an option given twice is refused unless it
  // is declared repeated.
  Parser& flag(std::string_view names, bool& out, std::string help);
  Parser& option(std::string_view names, std::string& out, std::string value, std::string help);
  Parser& option(std::string_view names, double& out, std::string value, std::string help, double min,
                 double max = std::numeric_limits<double>::max());
  Parser& option(std::string_view names, float& out, std::string value, std::string help, float min,
                 float max = std::numeric_limits<float>::max());
  template <std::integral T>
  Parser& option(std::string_view names, T& out, std::string value, std::string help, T min,
                 T max = std::numeric_limits<T>::max()) {
    return option(names, std::move(value), std::move(help), whole_number(first_long_name(names), out, min, max));
  }
  // One of `choices`, e.g. --variant full|no-correction|ik-only|all.
  Parser& choice(std::string_view names, std::string& out, std::vector<std::string> choices, std::string help);
  // Any value the caller parses itself (pairs like WxH, NAME=W).
  Parser& option(std::string_view names, std::string value, std::string help, Take take);
  Parser& repeated(std::string_view names, std::vector<std::string>& out, std::string value, std::string help);
  Parser& repeated(std::string_view names, std::string value, std::string help, Take take);
  // `--json [FILE]`: `out` becomes "" when given without a value (stdout by the convention). The
  // next argument is the value when it does not start with '-' ("-" itself is taken: stdout).
  Parser& optional_value(std::string_view names, std::optional<std::string>& out, std::string value, std::string help);
  // An old spelling that still works but is not shown: `alias("--output", "--out")`.
  Parser& alias(std::string_view old_name, std::string_view name);
  // The option or positional declared last must be given.
  Parser& required();

  Parser& positional(std::string name, std::string& out, std::string help);  // required unless .optional()
  Parser& positionals(std::string name, std::vector<std::string>& out, std::string help, std::size_t min = 0);
  Parser& optional();  // the positional declared last may be left out

  // A subcommand (`bundle create ...`): its own options, usage and help. Options of this parser
  // are taken before the command's name. command() says which one ran ("" when none).
  Parser& command(std::string name, std::string summary);
  const std::string& command() const { return chosen_; }
  // Text after the options in --help (examples, what the files hold).
  Parser& note(std::string text);

  // Parses; nullopt: go on and run. Otherwise the program exits with the value (0 after --help
  // or --version, 2 after a usage error, already printed).
  std::optional<int> parse(int argc, char** argv);
  std::optional<int> parse(const std::vector<std::string>& args);  // without the program name

  // Whether an option (any of its names) was given on the command line.
  bool given(std::string_view name) const;
  std::string usage() const;
  const std::string& program() const { return program_; }

  // After parsing: a usage error the declarations cannot say ("--bvh takes no --map"): printed
  // with the hint, returns 2. A failure of the work: "PROGRAM: what", returns 1.
  int usage_error(std::string_view why) const;
  int fail(std::string_view why) const;
  // Where the texts go (tests capture them).
  void set_streams(std::FILE* out, std::FILE* err);

 private:
  struct Option;
  struct Positional;
  Parser& add(std::string_view names, std::string value, std::string help, Take take, bool repeated,
              bool value_optional);
  Option* find(std::string_view name);
  const Option* find(std::string_view name) const;
  std::optional<int> parse_from(const std::vector<std::string>& args, std::size_t first);
  Status take_option(const std::vector<std::string>& args, std::size_t& i);
  bool looks_like_option(const std::string& arg) const;
  std::string root_name() const;
  Status take_positional(const std::string& text, std::size_t& next_positional);
  Status check_complete() const;
  std::string synopsis() const;
  std::string full_name() const;

  template <std::integral T>
  static Take whole_number(std::string what, T& out, T min, T max) {
    return [what = std::move(what), &out, min, max](const std::string& text) -> Status {
      if constexpr (std::is_signed_v<T>) {
        auto v = parse_integer(what, text, min, max);
        if (!v) return v.error();
        out = static_cast<T>(*v);
      } else {
        auto v = parse_unsigned(what, text, max);
        if (!v) return v.error();
        if (*v < min) return make_error(what + ": '" + text + "' is below " + std::to_string(min));
        out = static_cast<T>(*v);
      }
      return {};
    };
  }
  static std::string first_long_name(std::string_view names);

  std::string program_, summary_, chosen_;
  std::vector<std::string> notes_;
  std::vector<std::unique_ptr<Option>> options_;
  std::vector<std::unique_ptr<Positional>> positionals_;
  std::vector<std::unique_ptr<Parser>> commands_;
  const Parser* parent_ = nullptr;
  bool last_is_positional_ = false;
  std::FILE* out_ = stdout;
  std::FILE* err_ = stderr;
};

}  // namespace kiosk::cli
