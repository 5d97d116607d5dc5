// kinect2-probe: the Kinect v2 on a desk or in the field.
//   list                                  sensors: serial, firmware, USB speed, bus path
//   info [--serial S] [--json [OUT]]      firmware records, serial, depth intrinsics, P0 tables
//   record FILE --seconds S [--serial S]  the raw iso packets and the device's tables (record_file.hpp)
//   replay FILE [--json [OUT]] [--filters on|off] [--mount X,Y,Z,PITCH,YAW]
//                                         decode + track offline: frames, drops, visitor positions
//   synth FILE --seconds S [--flat-p0]    a recording of the synthetic sensor (forward model of
//                                         two people in the sim board's room), for desk tests
// Exit 0 on success, 1 with one line on stderr naming what failed, 2 on bad usage.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/cli.hpp"
#include "probe.hpp"

namespace {

using kiosk::tools::kinect2_probe::Options;

bool parse_mount(const std::string& text, kiosk::tools::kinect2_probe::Mount& m) {
  return std::sscanf(text.c_str(), "%f,%f,%f,%f,%f", &m.x_m, &m.y_m, &m.z_m, &m.pitch_down_deg, &m.yaw_deg) == 5;
}

void declare(kiosk::cli::Parser& cli, Options& o, std::string& filters) {
  cli.command("list", "sensors: serial, firmware, USB speed, bus path");
  kiosk::cli::Parser& info = cli.command("info", "firmware records, serial, depth intrinsics, P0 tables");
  info.option("--serial", o.serial, "S", "which sensor (default: the first)");
  info.optional_value("--json", o.json, "OUT", "as JSON, to OUT or stdout");
  kiosk::cli::Parser& record = cli.command("record", "the raw iso packets and the device's tables into FILE");
  record.positional("FILE", o.file, "the recording to write");
  record.option("--seconds", o.seconds, "S", "how long to record", 0.001, 3600.0);
  record.option("--serial", o.serial, "S", "which sensor (default: the first)");
  kiosk::cli::Parser& replay = cli.command("replay", "decode + track a recording offline: frames, drops, visitors");
  replay.positional("FILE", o.file, "the recording");
  replay.optional_value("--json", o.json, "OUT", "as JSON, to OUT or stdout");
  replay.choice("--filters", filters, {"on", "off"}, "the decoder's bilateral and edge filters (default on)");
  replay.option("--mount", "X,Y,Z,PITCH,YAW", "the sensor's mount (m, degrees)", [&o](const std::string& v) {
    return parse_mount(v, o.mount) ? kiosk::Status{}
                                   : kiosk::make_error("--mount: '" + v + "' is not five numbers X,Y,Z,PITCH,YAW");
  });
  kiosk::cli::Parser& synth = cli.command("synth", "a recording of the synthetic sensor (two people), for desk tests");
  synth.positional("FILE", o.file, "the recording to write");
  synth.option("--seconds", o.seconds, "S", "how long", 0.001, 3600.0);
  synth.flag("--flat-p0", o.flat_p0, "flat P0 phase tables");
}

}  // namespace

int main(int argc, char** argv) {
  namespace probe = kiosk::tools::kinect2_probe;
  Options o;
  std::string filters = "on";
  kiosk::cli::Parser cli("kinect2-probe", "the Kinect v2 on a desk or in the field");
  declare(cli, o, filters);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  if (cli.given("--filters")) o.decoder.bilateral_filter = o.decoder.edge_filter = filters == "on";
  const std::string& command = cli.command();
  if (command == "list") return probe::list_sensors(o);
  if (command == "info") return probe::info(o);
  if (command == "record") return probe::record(o);
  if (command == "replay") return probe::replay(o);
  return probe::synth(o);
}
