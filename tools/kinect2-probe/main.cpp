// kinect2-probe: the Kinect v2 on a desk or in the field.
//   list                                  sensors: serial, firmware, USB speed, bus path
//   info [--serial S] [--json]            firmware records, serial, depth intrinsics, P0 tables
//   record FILE --seconds S [--serial S]  the raw iso packets and the device's tables (record_file.hpp)
//   replay FILE [--json] [--filters on|off] [--mount X,Y,Z,PITCH,YAW]
//                                         decode + track offline: frames, drops, visitor positions
//   synth FILE --seconds S [--flat-p0]    a recording of the synthetic sensor (forward model of
//                                         two people in the sim board's room), for desk tests
// Exit 0 on success, 1 with one line on stderr naming what failed, 2 on bad usage.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "probe.hpp"

namespace {

using kiosk::tools::kinect2_probe::Options;

constexpr const char* kUsage =
    "usage: kinect2-probe list | info [--serial S] [--json] | record FILE --seconds S [--serial S] |\n"
    "       replay FILE [--json] [--filters on|off] [--mount X,Y,Z,PITCH,YAW] | synth FILE --seconds S [--flat-p0]";

bool parse_number(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == 0;
}

bool parse_mount(const std::string& text, kiosk::tools::kinect2_probe::Mount& m) {
  return std::sscanf(text.c_str(), "%f,%f,%f,%f,%f", &m.x_m, &m.y_m, &m.z_m, &m.pitch_down_deg, &m.yaw_deg) == 5;
}

bool parse(int argc, char** argv, std::string& command, Options& o) {
  if (argc < 2) return false;
  command = argv[1];
  int i = 2;
  if (command == "record" || command == "replay" || command == "synth") {
    if (argc < 3) return false;
    o.file = argv[i++];
  }
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--json") o.json = true;
    else if (a == "--flat-p0") o.flat_p0 = true;
    else if (a == "--serial" && has_value) o.serial = argv[++i];
    else if (a == "--seconds" && has_value) {
      if (!parse_number(argv[++i], o.seconds) || o.seconds <= 0 || o.seconds > 3600) return false;
    } else if (a == "--filters" && has_value) {
      const std::string v = argv[++i];
      if (v != "on" && v != "off") return false;
      o.decoder.bilateral_filter = o.decoder.edge_filter = v == "on";
    } else if (a == "--mount" && has_value) {
      if (!parse_mount(argv[++i], o.mount)) return false;
    } else {
      return false;
    }
  }
  return command == "list" || command == "info" || command == "record" || command == "replay" || command == "synth";
}

}  // namespace

int main(int argc, char** argv) {
  namespace probe = kiosk::tools::kinect2_probe;
  std::string command;
  Options o;
  if (!parse(argc, argv, command, o)) {
    std::fprintf(stderr, "%s\n", kUsage);
    return 2;
  }
  if (command == "list") return probe::list_sensors(o);
  if (command == "info") return probe::info(o);
  if (command == "record") return probe::record(o);
  if (command == "replay") return probe::replay(o);
  return probe::synth(o);
}
