// bvhinfo FILE [--scale S] [--frame N] [--json [OUT]]
//
// Prints what the capture import makes of a BVH file: joints and parents, channels, frames,
// rate, duration, how non-root translations were read, and with --frame the world position of
// every joint and end site at that frame (forward kinematics of the imported clip), in the file's
// own units times --scale (a file in centimetres needs --scale 0.01 to print metres).
// A file that does not import: exit 1 and one line "FILE:LINE: what" on stderr.
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "capture/bvh.hpp"
#include "core/number_text.hpp"

namespace {

using kiosk::capture::BvhClip;
using kiosk::capture::JointPositionMode;

struct Args {
  std::string path;
  double scale = 1.0;
  std::optional<long> frame;
  std::optional<std::string> json;  // --json [OUT]: "" is stdout
};

void declare(kiosk::cli::Parser& cli, Args& a) {
  cli.positional("FILE", a.path, "the BVH file");
  cli.option("--scale", "S", "file units to metres (default 1: positions in the file's units)",
             [&a](const std::string& v) -> kiosk::Status {
               auto scale = kiosk::parse_real("--scale", v, 0.0);
               if (scale && !(*scale > 0)) scale = kiosk::make_error("--scale: '" + v + "' must be above 0");
               if (!scale) return scale.error();
               a.scale = *scale;
               return {};
             });
  cli.option("--frame", "N", "also every joint's world position at frame N",
             [&a](const std::string& v) -> kiosk::Status {
               auto frame = kiosk::parse_integer("--frame", v, 0);
               if (!frame) return frame.error();
               a.frame = static_cast<long>(*frame);
               return {};
             });
  cli.optional_value("--json", a.json, "OUT", "as JSON, to OUT or stdout");
}

// Joints (ROOT/JOINT) and end sites of the skeleton, each in file order.
struct Split {
  std::vector<int> joints;          // skeleton indices
  std::vector<int> end_sites;       // skeleton indices
  std::vector<int> joint_index_of;  // skeleton index -> index in `joints` (-1: end site)
};

Split split(const kiosk::Skeleton& s) {
  Split out;
  out.joint_index_of.assign(static_cast<std::size_t>(s.joint_count()), -1);
  for (int i = 0; i < s.joint_count(); ++i) {
    if (s.is_end_site[static_cast<std::size_t>(i)]) {
      out.end_sites.push_back(i);
    } else {
      out.joint_index_of[static_cast<std::size_t>(i)] = static_cast<int>(out.joints.size());
      out.joints.push_back(i);
    }
  }
  return out;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : "0";
}

std::string json_point(const Eigen::Vector3f& p) {
  return "[" + json_number(p.x()) + "," + json_number(p.y()) + "," + json_number(p.z()) + "]";
}

template <class T, class F>
std::string json_list(const std::vector<T>& items, F&& item) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + item(items[i]);
  return out + "]";
}

const char* mode_name(JointPositionMode m) { return m == JointPositionMode::kAbsolute ? "absolute" : "add_to_offset"; }

std::string json_text(const BvhClip& bvh, const Split& sp, const std::vector<Eigen::Vector3f>* positions) {
  const kiosk::Skeleton& s = bvh.clip.skeleton;
  auto name = [&](int i) { return json_string(s.names[static_cast<std::size_t>(i)]); };
  auto parent = [&](int i) {
    const int p = s.parents[static_cast<std::size_t>(i)];
    return std::to_string(p < 0 ? -1 : sp.joint_index_of[static_cast<std::size_t>(p)]);
  };
  auto end_parent = [&](int i) { return name(s.parents[static_cast<std::size_t>(i)]); };
  auto channels = [&](int i) { return json_string(bvh.info.channels[static_cast<std::size_t>(i)]); };
  std::string out = "{\"joints\":" + json_list(sp.joints, name) + ",\"parents\":" + json_list(sp.joints, parent) +
                    ",\"end_sites\":" + json_list(sp.end_sites, end_parent) +
                    ",\"channels\":" + json_list(sp.joints, channels) +
                    ",\"channel_count\":" + std::to_string(bvh.info.channel_count) +
                    ",\"frames\":" + std::to_string(bvh.clip.frame_count()) + ",\"fps\":" + json_number(bvh.clip.fps) +
                    ",\"frame_time_s\":" + json_number(bvh.info.frame_time_s) +
                    ",\"duration_s\":" + json_number(bvh.clip.duration_s()) +
                    ",\"joint_positions\":" + json_string(mode_name(bvh.info.joint_positions_used)) +
                    ",\"folded_joint\":" + json_string(bvh.info.folded_joint) +
                    ",\"max_dropped_translation_m\":" + json_number(bvh.info.max_dropped_translation_m) +
                    ",\"ignored_frame_lines\":" + std::to_string(bvh.info.ignored_frame_lines);
  if (positions) {
    auto at = [&](int i) { return json_point((*positions)[static_cast<std::size_t>(i)]); };
    out += ",\"positions_m\":" + json_list(sp.joints, at) + ",\"end_site_positions_m\":" + json_list(sp.end_sites, at);
  }
  return out + "}";
}

void print_text(const BvhClip& bvh, const Split& sp, const std::vector<Eigen::Vector3f>* positions) {
  const kiosk::Skeleton& s = bvh.clip.skeleton;
  std::printf("joints %zu, end sites %zu, channels %d, frames %d, fps %g (frame time %g s), duration %.3f s\n",
              sp.joints.size(), sp.end_sites.size(), bvh.info.channel_count, bvh.clip.frame_count(), bvh.clip.fps,
              bvh.info.frame_time_s, bvh.clip.duration_s());
  std::printf("joint positions: %s%s%s; largest dropped translation %.4f m; ignored frame lines %d\n",
              mode_name(bvh.info.joint_positions_used),
              bvh.info.folded_joint.empty() ? "" : ", folded into the root: ", bvh.info.folded_joint.c_str(),
              bvh.info.max_dropped_translation_m, bvh.info.ignored_frame_lines);
  for (int i = 0; i < s.joint_count(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    const int p = s.parents[u];
    std::printf("%3d %-24s parent %-24s %s", i, s.names[u].c_str(),
                p < 0 ? "-" : s.names[static_cast<std::size_t>(p)].c_str(),
                s.is_end_site[u] ? "(end site)" : bvh.info.channels[u].c_str());
    if (positions) {
      const Eigen::Vector3f& q = (*positions)[u];
      std::printf("  at %.4f %.4f %.4f m", q.x(), q.y(), q.z());
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  kiosk::cli::Parser cli("bvhinfo", "what the capture import makes of a BVH file");
  declare(cli, a);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  const Args* args = &a;
  if (a.json)
    if (kiosk::Status s = kiosk::cli::check_output(*a.json); !s) return cli.fail(s.error().message);
  kiosk::capture::BvhReadOptions options;
  options.scale = args->scale;
  kiosk::Result<BvhClip> bvh = kiosk::capture::read_bvh(args->path, options);
  if (!bvh) return cli.fail(bvh.error().message);
  const kiosk::Skeleton& s = bvh->clip.skeleton;
  std::vector<Eigen::Vector3f> positions;
  if (args->frame) {
    if (*args->frame < 0 || *args->frame >= bvh->clip.frame_count())
      return cli.fail(args->path + ": --frame " + std::to_string(*args->frame) + " is out of range (0.." +
                      std::to_string(bvh->clip.frame_count() - 1) + ")");
    positions.resize(static_cast<std::size_t>(s.joint_count()));
    std::vector<Eigen::Quaternionf> rotations(positions.size());
    kiosk::local_to_model(s, bvh->clip.pose(static_cast<int>(*args->frame)), positions, rotations);
  }
  const Split sp = split(s);
  const std::vector<Eigen::Vector3f>* p = args->frame ? &positions : nullptr;
  if (args->json) {
    if (kiosk::Status s = kiosk::cli::write_output(*args->json, json_text(*bvh, sp, p)); !s)
      return cli.fail(s.error().message);
  } else {
    print_text(*bvh, sp, p);
  }
  return 0;
}
