// Explanation-state annotations of a take: Anvil .anvil XML (the tool the paper used) or a CSV
// of start_s,end_s,state. Both give tracks of labelled time intervals.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace kiosk::capture {

struct AnnotationElement {
  double start_s = 0;
  double end_s = 0;
  std::string label;
};

struct AnnotationTrack {
  std::string name;
  std::vector<AnnotationElement> elements;  // sorted by start, non-overlapping
};

struct Annotation {
  std::vector<AnnotationTrack> tracks;
  const AnnotationTrack* find_track(std::string_view name) const;
};

// Anvil: <annotation><body><track name=".."><el index=".." start=".." end="..">
// <attribute name="..">label</attribute></el>...</track></body></annotation>. The label is the
// text of the attribute named `label_attribute`, or of the first attribute when it is empty.
Result<Annotation> read_anvil(const std::string& path, const std::string& label_attribute = "");
Result<Annotation> parse_anvil(std::string_view xml, const std::string& name, const std::string& label_attribute = "");
// One track named "states" from lines "start_s,end_s,state" (a header line is allowed).
Result<Annotation> read_annotation_csv(const std::string& path);
Result<Annotation> parse_annotation_csv(std::string_view text, const std::string& name);
// Picks by extension (.anvil / .xml vs .csv).
Result<Annotation> read_annotation(const std::string& path, const std::string& label_attribute = "");

std::string format_anvil(const Annotation& annotation, const std::string& video_name = "");
Status write_anvil(const std::string& path, const Annotation& annotation);

}  // namespace kiosk::capture
