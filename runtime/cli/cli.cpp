#include "cli/cli.hpp"

#include <algorithm>
#include <cctype>

#include "cli/version.hpp"

namespace kiosk::cli {

struct Parser::Option {
  std::vector<std::string> names;  // "-o", "--out"; aliases are not shown
  std::size_t shown_names = 0;     // names[0..shown_names) appear in the usage
  std::string value;               // "" for a flag
  std::string help;
  Take take;
  bool repeated = false, value_optional = false, required = false;
  int given = 0;
  bool is_flag() const { return value.empty(); }
  std::string label() const {
    std::string s;
    for (std::size_t i = 0; i < shown_names; ++i) s += (i ? ", " : "") + names[i];
    if (is_flag()) return s;
    return s + (value_optional ? " [" + value + "]" : " " + value);
  }
};

struct Parser::Positional {
  std::string name, help;
  std::string* one = nullptr;
  std::vector<std::string>* many = nullptr;
  std::size_t min = 1;
  std::size_t count = 0;
};

namespace {

std::vector<std::string> split_names(std::string_view names) {
  std::vector<std::string> out;
  while (!names.empty()) {
    const auto comma = names.find(',');
    out.emplace_back(names.substr(0, comma));
    if (comma == std::string_view::npos) break;
    names.remove_prefix(comma + 1);
  }
  return out;
}

void print_table(std::string& out, const std::vector<std::pair<std::string, std::string>>& rows) {
  std::size_t width = 0;
  for (const auto& [label, help] : rows) width = std::max(width, label.size());
  width = std::min<std::size_t>(width, 30);
  for (const auto& [label, help] : rows) {
    out += "  " + label;
    if (label.size() > width) out += "\n  " + std::string(width, ' ');
    else out += std::string(width - label.size(), ' ');
    out += "  " + help + "\n";
  }
}

}  // namespace

Parser::Parser(std::string program, std::string summary) : program_(std::move(program)), summary_(std::move(summary)) {}

Parser::~Parser() = default;

std::string Parser::first_long_name(std::string_view names) {
  std::string first;
  for (const std::string& n : split_names(names)) {
    if (n.starts_with("--")) return n;
    if (first.empty()) first = n;
  }
  return first;
}

Parser& Parser::add(std::string_view names, std::string value, std::string help, Take take, bool repeated,
                    bool value_optional) {
  auto o = std::make_unique<Option>();
  o->names = split_names(names);
  o->shown_names = o->names.size();
  o->value = std::move(value);
  o->help = std::move(help);
  o->take = std::move(take);
  o->repeated = repeated;
  o->value_optional = value_optional;
  options_.push_back(std::move(o));
  last_is_positional_ = false;
  return *this;
}

Parser& Parser::flag(std::string_view names, bool& out, std::string help) {
  return add(
      names, "", std::move(help), [&out](const std::string&) { return out = true, Status{}; }, false, false);
}

Parser& Parser::option(std::string_view names, std::string& out, std::string value, std::string help) {
  return add(
      names, std::move(value), std::move(help), [&out](const std::string& v) { return out = v, Status{}; }, false,
      false);
}

Parser& Parser::option(std::string_view names, double& out, std::string value, std::string help, double min,
                       double max) {
  std::string what = first_long_name(names);
  return add(
      names, std::move(value), std::move(help),
      [what, &out, min, max](const std::string& v) { return parse_into(what, v, out, min, max); }, false, false);
}

Parser& Parser::option(std::string_view names, float& out, std::string value, std::string help, float min, float max) {
  std::string what = first_long_name(names);
  return add(
      names, std::move(value), std::move(help),
      [what, &out, min, max](const std::string& v) -> Status {
        auto r = parse_real(what, v, min, max);
        if (!r) return r.error();
        out = static_cast<float>(*r);
        return {};
      },
      false, false);
}

Parser& Parser::choice(std::string_view names, std::string& out, std::vector<std::string> choices, std::string help) {
  std::string what = first_long_name(names), value;
  for (const std::string& c : choices) value += (value.empty() ? "" : "|") + c;
  return add(
      names, value, std::move(help),
      [what, &out, choices, value](const std::string& v) -> Status {
        if (std::find(choices.begin(), choices.end(), v) == choices.end())
          return make_error(what + ": '" + v + "' is not one of " + value);
        out = v;
        return {};
      },
      false, false);
}

Parser& Parser::option(std::string_view names, std::string value, std::string help, Take take) {
  return add(names, std::move(value), std::move(help), std::move(take), false, false);
}

Parser& Parser::repeated(std::string_view names, std::vector<std::string>& out, std::string value, std::string help) {
  return add(
      names, std::move(value), std::move(help), [&out](const std::string& v) { return out.push_back(v), Status{}; },
      true, false);
}

Parser& Parser::repeated(std::string_view names, std::string value, std::string help, Take take) {
  return add(names, std::move(value), std::move(help), std::move(take), true, false);
}

Parser& Parser::optional_value(std::string_view names, std::optional<std::string>& out, std::string value,
                               std::string help) {
  return add(
      names, std::move(value), std::move(help), [&out](const std::string& v) { return out = v, Status{}; }, false,
      true);
}

Parser& Parser::alias(std::string_view old_name, std::string_view name) {
  if (Option* o = find(name)) o->names.emplace_back(old_name);
  return *this;
}

Parser& Parser::required() {
  if (last_is_positional_) positionals_.back()->min = std::max<std::size_t>(positionals_.back()->min, 1);
  else if (!options_.empty()) options_.back()->required = true;
  return *this;
}

Parser& Parser::positional(std::string name, std::string& out, std::string help) {
  auto p = std::make_unique<Positional>();
  p->name = std::move(name);
  p->help = std::move(help);
  p->one = &out;
  positionals_.push_back(std::move(p));
  last_is_positional_ = true;
  return *this;
}

Parser& Parser::positionals(std::string name, std::vector<std::string>& out, std::string help, std::size_t min) {
  auto p = std::make_unique<Positional>();
  p->name = std::move(name);
  p->help = std::move(help);
  p->many = &out;
  p->min = min;
  positionals_.push_back(std::move(p));
  last_is_positional_ = true;
  return *this;
}

Parser& Parser::optional() {
  if (last_is_positional_) positionals_.back()->min = 0;
  return *this;
}

Parser& Parser::command(std::string name, std::string summary) {
  commands_.push_back(std::make_unique<Parser>(std::move(name), std::move(summary)));
  Parser& child = *commands_.back();
  child.parent_ = this;
  child.out_ = out_;
  child.err_ = err_;
  return child;
}

Parser& Parser::note(std::string text) {
  notes_.push_back(std::move(text));
  return *this;
}

void Parser::set_streams(std::FILE* out, std::FILE* err) {
  out_ = out;
  err_ = err;
  for (auto& c : commands_) c->set_streams(out, err);
}

Parser::Option* Parser::find(std::string_view name) {
  for (auto& o : options_)
    if (std::find(o->names.begin(), o->names.end(), name) != o->names.end()) return o.get();
  return nullptr;
}

const Parser::Option* Parser::find(std::string_view name) const { return const_cast<Parser*>(this)->find(name); }

bool Parser::given(std::string_view name) const {
  const Option* o = find(name);
  if (o && o->given > 0) return true;
  for (const auto& c : commands_)
    if (c->program_ == chosen_ && c->given(name)) return true;
  return false;
}

std::string Parser::root_name() const { return parent_ ? parent_->root_name() : program_; }

// "-x" and "--x" are options; "-" and a negative number where a positional is expected are not.
bool Parser::looks_like_option(const std::string& a) const {
  if (a.size() < 2 || a[0] != '-') return false;
  const bool negative_number = std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.';
  return !(negative_number && find(a) == nullptr && !positionals_.empty());
}

std::string Parser::full_name() const { return parent_ ? parent_->full_name() + " " + program_ : program_; }

std::optional<int> Parser::parse(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parse(args);
}

std::optional<int> Parser::parse(const std::vector<std::string>& args) { return parse_from(args, 0); }

std::optional<int> Parser::parse_from(const std::vector<std::string>& args, std::size_t first) {
  chosen_.clear();  // a parser may parse again (tests): nothing of the last run counts
  for (auto& o : options_) o->given = 0;
  for (auto& p : positionals_) p->count = 0;
  std::size_t next_positional = 0;
  bool only_positionals = false;
  for (std::size_t i = first; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!only_positionals && (a == "--help" || a == "-h")) return std::fputs(usage().c_str(), out_), 0;
    // --version prints the version, unless a subcommand kept it as an old spelling of its own.
    if (!only_positionals && a == "--version" && !find(a))
      return std::fputs(version_text(root_name()).c_str(), out_), 0;
    Status s;
    if (!only_positionals && a == "--") {
      only_positionals = true;
      continue;
    }
    if (!only_positionals && looks_like_option(a)) {
      s = take_option(args, i);
    } else if (!commands_.empty() && chosen_.empty()) {
      for (auto& c : commands_)
        if (c->program_ == a) {
          chosen_ = a;
          return c->parse_from(args, i + 1);
        }
      s = make_error("unknown command '" + a + "'");
    } else {
      s = take_positional(a, next_positional);
    }
    if (!s) return usage_error(s.error().message);
  }
  if (!commands_.empty() && chosen_.empty()) return usage_error("a command is needed");
  if (Status s = check_complete(); !s) return usage_error(s.error().message);
  return std::nullopt;
}

Status Parser::take_option(const std::vector<std::string>& args, std::size_t& i) {
  std::string name = args[i];
  std::optional<std::string> value;
  if (const auto eq = name.find('='); name.starts_with("--") && eq != std::string::npos) {
    value = name.substr(eq + 1);
    name.resize(eq);
  }
  Option* o = find(name);
  if (!o && !name.starts_with("--") && name.size() > 2) {  // -oFILE
    o = find(name.substr(0, 2));
    if (o && !o->is_flag()) value = name.substr(2), name.resize(2);
    else o = nullptr;
  }
  if (!o) return make_error("unknown option '" + args[i] + "'");
  if (o->given > 0 && !o->repeated) return make_error(name + " is given more than once");
  if (o->is_flag()) {
    if (value) return make_error(name + " takes no value");
  } else if (!value) {
    const bool next_exists = i + 1 < args.size();
    if (o->value_optional) {
      if (next_exists && (args[i + 1] == "-" || !args[i + 1].starts_with("-"))) value = args[++i];
      else value = std::string();
    } else {
      if (!next_exists) return make_error(name + " needs a value (" + o->value + ")");
      value = args[++i];
    }
  }
  ++o->given;
  return o->take(value.value_or(std::string()));
}

Status Parser::take_positional(const std::string& text, std::size_t& next) {
  while (next < positionals_.size() && positionals_[next]->one && positionals_[next]->count == 1) ++next;
  if (next >= positionals_.size()) return make_error("unexpected argument '" + text + "'");
  Positional& p = *positionals_[next];
  ++p.count;
  if (p.one) *p.one = text;
  else p.many->push_back(text);
  return {};
}

Status Parser::check_complete() const {
  for (const auto& o : options_)
    if (o->required && o->given == 0) return make_error(o->names[o->shown_names - 1] + " " + o->value + " is required");
  for (const auto& p : positionals_)
    if (p->count < p->min) return make_error(p->name + " is missing");
  return {};
}

std::string Parser::synopsis() const {
  std::string s = full_name();
  if (!commands_.empty()) return s + (options_.empty() ? "" : " [OPTIONS]") + " COMMAND [ARGS]";
  for (const auto& o : options_)
    if (o->required) s += " " + o->names[o->shown_names - 1] + " " + o->value;
  if (std::any_of(options_.begin(), options_.end(), [](const auto& o) { return !o->required; })) s += " [OPTIONS]";
  for (const auto& p : positionals_) {
    std::string n = p->many ? p->name + "..." : p->name;
    s += " " + (p->min == 0 ? "[" + n + "]" : n);
  }
  return s;
}

std::string Parser::usage() const {
  std::string out = "usage: " + synopsis() + "\n" + summary_ + "\n";
  std::vector<std::pair<std::string, std::string>> rows;
  if (!commands_.empty()) {
    out += "\ncommands (" + full_name() + " COMMAND --help for each):\n";
    for (const auto& c : commands_) rows.emplace_back(c->program_, c->summary_);
    print_table(out, rows);
    rows.clear();
  }
  if (!positionals_.empty()) {
    out += "\narguments:\n";
    for (const auto& p : positionals_) rows.emplace_back(p->name, p->help);
    print_table(out, rows);
    rows.clear();
  }
  out += "\noptions:\n";
  for (const auto& o : options_)
    rows.emplace_back(o->label(), o->help + (o->required ? " (required)" : o->repeated ? " (repeatable)" : ""));
  rows.emplace_back("-h, --help", "print this help and exit");
  if (!find("--version")) rows.emplace_back("--version", "print the version and the blob format versions and exit");
  print_table(out, rows);
  for (const std::string& n : notes_) out += "\n" + n + "\n";
  return out;
}

int Parser::usage_error(std::string_view why) const {
  std::fprintf(err_, "%s: %.*s\nTry '%s --help'.\n", root_name().c_str(), static_cast<int>(why.size()), why.data(),
               full_name().c_str());
  return kExitUsage;
}

int Parser::fail(std::string_view why) const {
  std::fprintf(err_, "%s: %.*s\n", root_name().c_str(), static_cast<int>(why.size()), why.data());
  return kExitFailure;
}

}  // namespace kiosk::cli
