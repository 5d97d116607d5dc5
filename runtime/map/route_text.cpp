#include "map/route_text.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace kiosk::map {
namespace {

std::string_view turn_en(Turn t) {
  switch (t) {
    case Turn::slight_left:
      return "bear left";
    case Turn::left:
      return "turn left";
    case Turn::sharp_left:
      return "turn sharp left";
    case Turn::slight_right:
      return "bear right";
    case Turn::right:
      return "turn right";
    case Turn::sharp_right:
      return "turn sharp right";
    case Turn::u_turn:
      return "turn back";
    case Turn::straight:
    case Turn::arrive:
      return "keep going";
  }
  return "keep going";
}

std::string_view turn_ja(Turn t) {
  switch (t) {
    case Turn::slight_left:
      return "左斜め前に進みます";
    case Turn::left:
      return "左に曲がります";
    case Turn::sharp_left:
      return "左に大きく曲がります";
    case Turn::slight_right:
      return "右斜め前に進みます";
    case Turn::right:
      return "右に曲がります";
    case Turn::sharp_right:
      return "右に大きく曲がります";
    case Turn::u_turn:
      return "引き返します";
    case Turn::straight:
    case Turn::arrive:
      return "そのまま進みます";
  }
  return "そのまま進みます";
}

std::string_view name_en(const MapView& map, std::uint32_t dest) {
  if (dest == kNone) return {};
  const auto& d = map.destinations()[dest];
  auto n = map.text(d.name_en);
  return n.empty() ? map.text(d.id) : n;
}

std::string_view name_ja(const MapView& map, std::uint32_t dest) {
  if (dest == kNone) return {};
  auto n = map.text(map.destinations()[dest].name_ja);
  return n.empty() ? name_en(map, dest) : n;
}

}  // namespace

int spoken_distance_m(float ground_m) {
  if (!(ground_m > 0.0f)) return 0;
  const float step = ground_m > 300.0f ? 50.0f : 10.0f;
  return int(std::max(step, std::round(ground_m / step) * step));
}

void write_leg_text(const MapView& map, const Leg& leg, bool first, std::string& en, std::string& ja) {
  const int metres = spoken_distance_m(leg.ground_length_m);
  const std::string dist = std::to_string(metres);
  en.clear();
  ja.clear();
  en += first ? "From here, go straight" : "Go straight";
  ja += "まっすぐ";
  if (metres > 0) {
    en += " for about " + dist + " m";
    ja += "約" + dist + "メートル";
  }
  const auto landmark_en = name_en(map, leg.landmark);
  const auto landmark_ja = name_ja(map, leg.landmark);
  if (leg.turn == Turn::arrive) {
    if (landmark_en.empty()) {
      en += " to the end.";
      ja += "進みます。";
    } else {
      en += ", and ";
      en += landmark_en;
      en += " is in front of you.";
      ja += "進むと、";
      ja += landmark_ja;
      ja += "に着きます。";
    }
    return;
  }
  if (!landmark_en.empty()) {
    en += " past ";
    en += landmark_en;
    ja += "進み、";
    ja += landmark_ja;
    ja += "のところで";
  } else {
    ja += "進み、";
  }
  en += ", then ";
  en += turn_en(leg.turn);
  en += ".";
  ja += turn_ja(leg.turn);
  ja += "。";
}

}  // namespace kiosk::map
