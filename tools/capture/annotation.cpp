// Annotations: Anvil XML (pugixml, which reports errors by value: nothing here throws) and the
// CSV form. Elements of a track are sorted by start and must not overlap; every error names the
// file, the line and the track / element.
#include "capture/annotation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <pugixml.hpp>
#include <sstream>

#include "core/file_io.hpp"

namespace kiosk::capture {

const AnnotationTrack* Annotation::find_track(std::string_view name) const {
  for (const AnnotationTrack& t : tracks) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

namespace {

std::optional<double> parse_seconds(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

int line_of(std::string_view text, std::ptrdiff_t offset) {
  if (offset < 0) return 0;
  const auto end = std::min(text.size(), static_cast<std::size_t>(offset));
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

// Sorts by start and refuses overlaps; `where(i)` names element i (after sorting) in errors.
template <class Where>
Status sort_and_check(AnnotationTrack& track, std::vector<Where>& where) {
  std::vector<std::size_t> order(track.elements.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return track.elements[a].start_s < track.elements[b].start_s; });
  std::vector<AnnotationElement> sorted;
  std::vector<Where> sorted_where;
  for (std::size_t i : order) {
    sorted.push_back(std::move(track.elements[i]));
    sorted_where.push_back(std::move(where[i]));
  }
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].start_s < sorted[i - 1].end_s) {
      return make_error(sorted_where[i] + ": overlaps the element that starts at " +
                        std::to_string(sorted[i - 1].start_s) + " s");
    }
  }
  track.elements = std::move(sorted);
  where = std::move(sorted_where);
  return {};
}

Status check_interval(const AnnotationElement& e, const std::string& where) {
  if (e.start_s < 0) return make_error(where + ": negative start");
  if (e.end_s <= e.start_s) return make_error(where + ": end is not after start");
  return {};
}

class AnvilParser {
 public:
  AnvilParser(std::string_view xml, const std::string& name, const std::string& label_attribute)
      : xml_(xml), name_(name), label_attribute_(label_attribute) {}

  Result<Annotation> run() {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(xml_.data(), xml_.size());
    if (!parsed) {
      return make_error(name_ + ":" + std::to_string(line_of(xml_, parsed.offset)) + ": XML: " + parsed.description());
    }
    const pugi::xml_node root = doc.child("annotation");
    if (!root) return make_error(name_ + ": no <annotation> element");
    const pugi::xml_node body = root.child("body");
    if (!body) return make_error(at(root) + "<annotation> has no <body>");
    Annotation out;
    for (pugi::xml_node track : body.children("track")) {
      Result<AnnotationTrack> t = parse_track(track);
      if (!t) return t.error();
      if (out.find_track(t->name)) return make_error(at(track) + "second track named '" + t->name + "'");
      out.tracks.push_back(std::move(*t));
    }
    return out;
  }

 private:
  std::string at(const pugi::xml_node& node) const {
    return name_ + ":" + std::to_string(line_of(xml_, node.offset_debug())) + ": ";
  }

  Result<AnnotationTrack> parse_track(const pugi::xml_node& track) {
    AnnotationTrack out;
    out.name = track.attribute("name").value();
    if (out.name.empty()) return make_error(at(track) + "<track> without a name");
    std::vector<std::string> where;
    for (pugi::xml_node el : track.children("el")) {
      const std::string here = at(el) + "track '" + out.name + "' el index=" + el.attribute("index").value();
      Result<AnnotationElement> e = parse_element(el, here);
      if (!e) return e.error();
      out.elements.push_back(std::move(*e));
      where.push_back(here);
    }
    if (Status st = sort_and_check(out, where); !st) return st.error();
    return out;
  }

  Result<AnnotationElement> parse_element(const pugi::xml_node& el, const std::string& here) const {
    AnnotationElement e;
    const std::optional<double> start = parse_seconds(el.attribute("start").value());
    const std::optional<double> end = parse_seconds(el.attribute("end").value());
    if (!start) return make_error(here + ": missing or bad start");
    if (!end) return make_error(here + ": missing or bad end");
    e.start_s = *start;
    e.end_s = *end;
    if (Status st = check_interval(e, here); !st) return st.error();
    pugi::xml_node label = label_attribute_.empty()
                               ? el.child("attribute")
                               : el.find_child_by_attribute("attribute", "name", label_attribute_.c_str());
    if (!label) {
      return make_error(here + ": no attribute" +
                        (label_attribute_.empty() ? "" : " named '" + label_attribute_ + "'"));
    }
    e.label = trim(label.text().get());
    if (e.label.empty()) return make_error(here + ": empty label");
    return e;
  }

  std::string_view xml_;
  const std::string& name_;
  const std::string& label_attribute_;
};

bool has_extension(const std::string& path, std::initializer_list<const char*> extensions) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find_if(extensions.begin(), extensions.end(), [&](const char* e) { return ext == e; }) !=
         extensions.end();
}

std::string seconds_text(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("0");
}

}  // namespace

Result<Annotation> parse_anvil(std::string_view xml, const std::string& name, const std::string& label_attribute) {
  return AnvilParser(xml, name, label_attribute).run();
}

Result<Annotation> read_anvil(const std::string& path, const std::string& label_attribute) {
  Result<std::string> text = read_file_text(path, kMaxTextFileBytes);
  if (!text) return text.error();
  return parse_anvil(*text, path, label_attribute);
}

Result<Annotation> parse_annotation_csv(std::string_view text, const std::string& name) {
  AnnotationTrack track{"states", {}};
  std::vector<std::string> where;
  int line_number = 0;
  bool first_content = true;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string line = trim(text.substr(pos, eol - pos));
    pos = eol + 1;
    ++line_number;
    if (line.empty() || line.front() == '#') continue;
    const std::string here = name + ":" + std::to_string(line_number);
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(trim(f));
    if (line.back() == ',') fields.emplace_back();
    const bool header = first_content && fields.size() >= 1 && !parse_seconds(fields[0]);
    first_content = false;
    if (header) continue;  // e.g. "start_s,end_s,state"
    if (fields.size() != 3)
      return make_error(here + ": expected 3 fields start_s,end_s,state, found " + std::to_string(fields.size()));
    const std::optional<double> start = parse_seconds(fields[0]);
    const std::optional<double> end = parse_seconds(fields[1]);
    if (!start) return make_error(here + ": bad start '" + fields[0] + "'");
    if (!end) return make_error(here + ": bad end '" + fields[1] + "'");
    AnnotationElement e{*start, *end, fields[2]};
    if (Status st = check_interval(e, here); !st) return st.error();
    if (e.label.empty()) return make_error(here + ": empty state");
    track.elements.push_back(std::move(e));
    where.push_back(here);
  }
  if (Status st = sort_and_check(track, where); !st) return st.error();
  Annotation out;
  out.tracks.push_back(std::move(track));
  return out;
}

Result<Annotation> read_annotation_csv(const std::string& path) {
  Result<std::string> text = read_file_text(path, kMaxTextFileBytes);
  if (!text) return text.error();
  return parse_annotation_csv(*text, path);
}

Result<Annotation> read_annotation(const std::string& path, const std::string& label_attribute) {
  if (has_extension(path, {".anvil", ".xml"})) return read_anvil(path, label_attribute);
  if (has_extension(path, {".csv"})) return read_annotation_csv(path);
  return make_error(path + ": unknown annotation format (expected .anvil, .xml or .csv)");
}

std::string format_anvil(const Annotation& annotation, const std::string& video_name) {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child("annotation");
  pugi::xml_node head = root.append_child("head");
  if (!video_name.empty()) head.append_child("video").append_attribute("src") = video_name.c_str();
  pugi::xml_node body = root.append_child("body");
  for (const AnnotationTrack& t : annotation.tracks) {
    pugi::xml_node track = body.append_child("track");
    track.append_attribute("name") = t.name.c_str();
    track.append_attribute("type") = "primary";
    for (std::size_t i = 0; i < t.elements.size(); ++i) {
      const AnnotationElement& e = t.elements[i];
      pugi::xml_node el = track.append_child("el");
      el.append_attribute("index") = std::to_string(i).c_str();
      el.append_attribute("start") = seconds_text(e.start_s).c_str();
      el.append_attribute("end") = seconds_text(e.end_s).c_str();
      pugi::xml_node attribute = el.append_child("attribute");
      attribute.append_attribute("name") = "label";
      attribute.text() = e.label.c_str();
    }
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

Status write_anvil(const std::string& path, const Annotation& annotation) {
  return write_file_atomic(path, format_anvil(annotation));
}

}  // namespace kiosk::capture
