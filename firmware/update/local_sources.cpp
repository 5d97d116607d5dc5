#include "firmware/update/local_sources.hpp"

#include <algorithm>
#include <sstream>

#include "core/file_io.hpp"

namespace kiosk::update {
namespace {

std::string unescape_octal(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 3 < s.size()) {
      const std::string digits = s.substr(i + 1, 3);
      if (digits.size() == 3 &&
          std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '7'; })) {
        out += static_cast<char>(std::stoi(digits, nullptr, 8));
        i += 3;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}

}  // namespace

std::vector<std::filesystem::path> bundles_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file(ec) && name.size() > std::string(kBundleSuffix).size() && name[0] != '.' &&
        name.ends_with(kBundleSuffix))
      found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

Result<std::vector<std::string>> parse_mountinfo(const std::string& text, const std::string& name) {
  std::vector<std::string> points;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::istringstream fields(line);
    std::string id, parent, dev, root, point;
    if (!(fields >> id >> parent >> dev >> root >> point) || point.empty() || point[0] != '/')
      return make_error(name + ": line " + std::to_string(number) + ": not a mountinfo line");
    points.push_back(unescape_octal(point));
  }
  return points;
}

Result<std::set<std::string>> UsbWatcher::mounted() const {
  auto text = read_file_text(mountinfo_.string());
  if (!text) return text.error();
  auto points = parse_mountinfo(*text, mountinfo_.string());
  if (!points) return points.error();
  return std::set<std::string>(points->begin(), points->end());
}

Status UsbWatcher::start() {
  auto now = mounted();
  if (!now) return now.error();
  known_ = std::move(*now);
  return {};
}

Result<std::vector<std::filesystem::path>> UsbWatcher::poll() {
  auto now = mounted();
  if (!now) return now.error();
  std::vector<std::filesystem::path> found;
  for (const std::string& point : *now)
    if (!known_.count(point))
      for (const auto& b : bundles_in(point)) found.push_back(b);
  known_ = std::move(*now);
  return found;
}

}  // namespace kiosk::update
