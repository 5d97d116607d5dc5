// The HIERARCHY part of a BVH file: ROOT, JOINT and End Site blocks with OFFSET and CHANNELS.
// Parsed without recursion (an explicit stack of open blocks), so deep nesting cannot overflow
// the call stack; the joint count is capped.
#include "capture/bvh_hierarchy.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <unordered_set>

namespace kiosk::capture::detail {

namespace {

constexpr std::array<const char*, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                      "Xrotation", "Yrotation", "Zrotation"};

std::optional<Channel> parse_channel(std::string_view text) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    if (text == kChannelNames[i]) return static_cast<Channel>(i);
  }
  return std::nullopt;
}

std::string quoted(std::string_view text) {
  if (text.empty()) return "end of file";
  return "'" + std::string(text.substr(0, 40)) + "'";
}

class HierarchyParser {
 public:
  explicit HierarchyParser(Lexer& lexer) : lex_(lexer) {}

  Result<RawHierarchy> run() {
    if (Status st = expect("HIERARCHY", "the file to start with HIERARCHY"); !st) return st.error();
    const Token root = lex_.next();
    if (root.text != "ROOT") return lex_.error(root.line, "expected ROOT, found " + quoted(root.text));
    if (Status st = open_joint(false); !st) return st.error();
    while (!open_.empty()) {
      if (Status st = statement(); !st) return st.error();
    }
    if (Status st = name_end_sites(); !st) return st.error();
    return std::move(out_);
  }

 private:
  Status expect(std::string_view word, const std::string& what) {
    const Token t = lex_.next();
    if (t.text != word) return lex_.error(t.line, "expected " + what + ", found " + quoted(t.text));
    return {};
  }

  RawJoint& current() { return out_.joints[static_cast<std::size_t>(open_.back())]; }

  // After ROOT / JOINT (name follows) or "End" (Site follows): adds the joint and its '{'.
  Status open_joint(bool end_site) {
    const Token name = lex_.next();
    if (end_site ? name.text != "Site" : (name.text.empty() || name.text == "{" || name.text == "}")) {
      return lex_.error(name.line,
                        end_site ? "expected 'Site' after 'End'" : "expected a joint name, found " + quoted(name.text));
    }
    if (out_.joints.size() >= static_cast<std::size_t>(kMaxJoints)) {
      return lex_.error(name.line, "absurd size: more than " + std::to_string(kMaxJoints) + " joints");
    }
    RawJoint joint;
    joint.name = end_site ? std::string() : std::string(name.text);
    joint.parent = open_.empty() ? -1 : open_.back();
    joint.end_site = end_site;
    joint.line = name.line;
    if (!open_.empty() && current().end_site) {
      return lex_.error(name.line, "an End Site cannot contain joints");
    }
    if (Status st = expect("{", "'{'"); !st) return st;
    out_.joints.push_back(std::move(joint));
    open_.push_back(static_cast<int>(out_.joints.size()) - 1);
    seen_offset_.push_back(false);
    return {};
  }

  Status statement() {
    const Token t = lex_.next();
    if (t.text == "OFFSET") return offset(t.line);
    if (t.text == "CHANNELS") return channels(t.line);
    if (t.text == "JOINT") return open_joint(false);
    if (t.text == "End") return open_joint(true);
    if (t.text == "}") return close(t.line);
    if (t.text.empty()) {
      return lex_.error(t.line, "truncated: end of file inside '" + display_name(current()) + "' (opened at line " +
                                    std::to_string(current().line) + ")");
    }
    return lex_.error(t.line, "unexpected " + quoted(t.text) + " in '" + display_name(current()) + "'");
  }

  static std::string display_name(const RawJoint& j) { return j.end_site ? "End Site" : j.name; }

  Status offset(int line) {
    if (seen_offset_.back()) return lex_.error(line, "second OFFSET in '" + display_name(current()) + "'");
    seen_offset_.back() = true;
    for (int axis = 0; axis < 3; ++axis) {
      const Token t = lex_.next();
      const std::optional<double> v = parse_double(t.text);
      if (!v) return lex_.error(t.line, "OFFSET: expected a number, found " + quoted(t.text));
      if (!std::isfinite(*v)) return lex_.error(t.line, "OFFSET: value is NaN or infinite");
      current().offset[axis] = *v;
    }
    return {};
  }

  Status channels(int line) {
    RawJoint& joint = current();
    if (joint.end_site) return lex_.error(line, "an End Site has no CHANNELS");
    if (!joint.channels.empty()) return lex_.error(line, "second CHANNELS in '" + joint.name + "'");
    const Token count = lex_.next();
    const std::optional<double> n = parse_double(count.text);
    if (!n || *n != std::floor(*n) || *n < 0 || *n > 6) {
      return lex_.error(count.line, "CHANNELS: expected a count from 0 to 6, found " + quoted(count.text));
    }
    std::array<bool, 6> used{};
    for (int i = 0; i < static_cast<int>(*n); ++i) {
      const Token t = lex_.next();
      const std::optional<Channel> c = parse_channel(t.text);
      if (!c) return lex_.error(t.line, "unknown channel " + quoted(t.text));
      if (used[static_cast<std::size_t>(*c)]) return lex_.error(t.line, "channel " + quoted(t.text) + " given twice");
      used[static_cast<std::size_t>(*c)] = true;
      joint.channels.push_back(*c);
    }
    joint.first_value = out_.value_count;
    out_.value_count += static_cast<int>(joint.channels.size());
    return {};
  }

  Status close(int line) {
    if (!seen_offset_.back()) return lex_.error(line, "'" + display_name(current()) + "' has no OFFSET");
    open_.pop_back();
    seen_offset_.pop_back();
    return {};
  }

  // Real joint names must be unique; end sites get "<parent>_end", suffixed until unique.
  Status name_end_sites() {
    std::unordered_set<std::string> names;
    for (const RawJoint& j : out_.joints) {
      if (!j.end_site && !names.insert(j.name).second) {
        return lex_.error(j.line, "duplicate joint name '" + j.name + "'");
      }
    }
    for (RawJoint& j : out_.joints) {
      if (!j.end_site) continue;
      const std::string base = out_.joints[static_cast<std::size_t>(j.parent)].name + "_end";
      std::string name = base;
      for (int n = 2; names.count(name) != 0; ++n) name = base + std::to_string(n);
      names.insert(name);
      j.name = std::move(name);
    }
    return {};
  }

  Lexer& lex_;
  RawHierarchy out_;
  std::vector<int> open_;          // indices of the blocks not yet closed
  std::vector<bool> seen_offset_;  // per open block
};

}  // namespace

Result<RawHierarchy> parse_hierarchy(Lexer& lexer) { return HierarchyParser(lexer).run(); }

const char* channel_name(Channel channel) { return kChannelNames[static_cast<std::size_t>(channel)]; }
bool is_position(Channel channel) { return channel <= Channel::kZpos; }
int channel_axis(Channel channel) { return static_cast<int>(channel) % 3; }

}  // namespace kiosk::capture::detail
