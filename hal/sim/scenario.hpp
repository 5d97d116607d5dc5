// A sim scenario: a whole visit scripted on a timeline, read from a TOML file (format in
// hal/sim/README.md). The sim backends play it: SimInputLines (presence and button edges, with
// chatter), SimDepthSource (the people, rendered into depth images), SimAudioSource (WAV clips).
// Times are seconds from the start of the run.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace kiosk::hal::sim {

// A line going active at at_s and inactive hold_s later, with `chatter` extra bounces
// (chatter_ms apart) at each edge, as a real contact makes.
struct LinePress {
  double at_s = 0;
  std::string line;      // a line name from the board config: "select", "presence", ...
  double hold_s = 0.12;  // presence events use a long hold, or set_active below
  int chatter = 0;
  double chatter_ms = 1.5;
  int source_line = 0;  // where it stands in the scenario file (for errors found later)
};

// A level change of a line (e.g. presence on at 3 s, off at 40 s).
struct LineLevel {
  double at_s = 0;
  std::string line;
  bool active = true;
  int chatter = 0;  // optional bounces at the change, as for a press
  double chatter_ms = 1.5;
  int source_line = 0;
};

// A person's floor position (world x, z in metres) at times; linear in between. Before the
// first and after the last keyframe the person is not in the room.
struct PathKey {
  double at_s = 0;
  Eigen::Vector2f floor_xz_m = Eigen::Vector2f::Zero();
};

struct Person {
  std::string name;  // "visitor", "passer-by"
  float height_m = 1.70f;
  std::vector<PathKey> path;  // sorted by at_s
  int source_line = 0;
};

struct AudioClip {
  double at_s = 0;
  std::filesystem::path wav;  // 16 kHz mono 16-bit PCM WAV (relative paths: to the scenario file)
  int source_line = 0;
};

// Something that happens to the box rather than in the room: a content-update bundle arriving
// at at_s (the sim board drops it into the update inbox, as a USB courier or a pull would).
struct BundleArrival {
  double at_s = 0;
  std::filesystem::path bundle;  // relative paths: to the scenario file
  int source_line = 0;
};

// The static room the depth camera sees besides the people: the floor (y = 0) and the wall
// (z = 0) always; side walls and a back wall when given (0 = none).
struct Room {
  bool side_walls = false;
  float side_wall_x_min_m = -3.0f;
  float side_wall_x_max_m = 4.0f;
  float back_wall_z_m = 0.0f;
};

struct Scenario {
  std::string source_name;  // the file it came from, as errors name it
  std::string name;
  double duration_s = 60;
  std::vector<LinePress> presses;
  std::vector<LineLevel> levels;
  std::vector<Person> people;
  std::vector<AudioClip> audio;
  std::vector<BundleArrival> bundles;  // [[event]] bundle = ..., sorted by at_s
  float noise_floor_dbfs = -60;        // the sim microphone's noise floor between and under clips
  Room room;
  std::uint64_t seed = 1;  // depth noise and microphone noise
};

// A person's floor position at t_s, or false when they are not in the room then.
bool person_floor_at(const Person& person, double t_s, Eigen::Vector2f* floor_xz_m);

// Reads and checks a scenario; errors name the file, the line and the key.
Result<Scenario> load_scenario(const std::filesystem::path& file);
Result<Scenario> parse_scenario(std::string_view toml_text, const std::string& source_name,
                                const std::filesystem::path& base_dir);

}  // namespace kiosk::hal::sim
