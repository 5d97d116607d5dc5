#include "render/body_parts.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace kiosk::render {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool has(const std::string& s, const char* word) { return s.find(word) != std::string::npos; }

// Part a joint's own bone belongs to, from its name; order matters ("forearm" before "arm").
BodyPart part_from_name(std::string_view name) {
  const std::string n = lower(name);
  if (has(n, "root")) return BodyPart::kNone;
  if (has(n, "index") || has(n, "finger")) return BodyPart::kFinger;
  if (has(n, "thumb")) return BodyPart::kThumb;
  if (has(n, "hand") || has(n, "wrist")) return BodyPart::kHand;
  if (has(n, "forearm") || has(n, "lowerarm") || has(n, "elbow")) return BodyPart::kForearm;
  if (has(n, "upperarm") || has(n, "arm")) return BodyPart::kUpperArm;
  if (has(n, "clavicle") || has(n, "collar") || has(n, "shoulder")) return BodyPart::kClavicle;
  if (has(n, "toe")) return BodyPart::kToe;
  if (has(n, "foot") || has(n, "ankle")) return BodyPart::kFoot;
  if (has(n, "upleg") || has(n, "upperleg") || has(n, "thigh")) return BodyPart::kThigh;
  if (has(n, "hipjoint")) return BodyPart::kPelvis;
  if (has(n, "leg") || has(n, "knee") || has(n, "shin") || has(n, "calf")) return BodyPart::kShank;
  if (has(n, "head")) return BodyPart::kHead;
  if (has(n, "neck")) return BodyPart::kNeck;
  if (has(n, "hip") || has(n, "pelvis")) return BodyPart::kTorso;
  if (has(n, "spine") || has(n, "chest") || has(n, "back") || has(n, "torso") || has(n, "abdomen"))
    return BodyPart::kTorso;
  return BodyPart::kOther;
}

float lerp(float a, float b, float t) { return a + (b - a) * t; }

// Torso half-width and half-depth (metres at H = 1.70) against height / H.
void torso_at(float height_frac, float& side, float& depth) {
  struct Row {
    float h, side, depth;
  };
  static constexpr std::array<Row, 6> kRows{{{0.48f, 0.150f, 0.100f},
                                             {0.55f, 0.155f, 0.105f},
                                             {0.62f, 0.130f, 0.095f},
                                             {0.72f, 0.150f, 0.105f},
                                             {0.78f, 0.140f, 0.095f},
                                             {0.84f, 0.080f, 0.070f}}};
  const float h = std::clamp(height_frac, kRows.front().h, kRows.back().h);
  for (std::size_t i = 1; i < kRows.size(); ++i) {
    if (h <= kRows[i].h) {
      const float t = (h - kRows[i - 1].h) / (kRows[i].h - kRows[i - 1].h);
      side = lerp(kRows[i - 1].side, kRows[i].side, t);
      depth = lerp(kRows[i - 1].depth, kRows[i].depth, t);
      return;
    }
  }
  side = kRows.back().side;
  depth = kRows.back().depth;
}

}  // namespace

BodyPart classify_bone(const Skeleton& skeleton, int parent, int child) {
  const BodyPart own = part_from_name(skeleton.names[static_cast<std::size_t>(parent)]);
  if (own != BodyPart::kTorso) return own;
  // A torso joint's bones to the legs and arms are the pelvis and the shoulder yoke.
  const BodyPart next = skeleton.is_end_site[static_cast<std::size_t>(child)]
                            ? BodyPart::kOther
                            : part_from_name(skeleton.names[static_cast<std::size_t>(child)]);
  if (next == BodyPart::kThigh || next == BodyPart::kPelvis) return BodyPart::kPelvis;
  if (next == BodyPart::kClavicle) return BodyPart::kClavicle;
  // The root's bone up the spine is the belly and hips: trousers, so the shirt's hem sits at
  // the waist joint instead of cutting jaggedly through the pelvis.
  const int grandparent = skeleton.parents[static_cast<std::size_t>(parent)];
  const bool lowest_torso_joint =
      grandparent < 0 || part_from_name(skeleton.names[static_cast<std::size_t>(grandparent)]) == BodyPart::kNone;
  if (lowest_torso_joint && next == BodyPart::kTorso) return BodyPart::kLowerTorso;
  return BodyPart::kTorso;
}

BoneShape bone_shape(BodyPart part, float start_height_frac, float end_height_frac, float bone_length_m) {
  auto round = [](float r0, float r1) { return BoneShape{r0, r0, r1, r1}; };
  switch (part) {
    case BodyPart::kTorso:
    case BodyPart::kLowerTorso: {
      BoneShape s{};
      torso_at(start_height_frac, s.side_start_m, s.depth_start_m);
      torso_at(end_height_frac, s.side_end_m, s.depth_end_m);
      return s;
    }
    case BodyPart::kPelvis:
      return BoneShape{0.085f, 0.090f, 0.080f, 0.080f};
    case BodyPart::kNeck:
      return round(0.052f, 0.048f);
    case BodyPart::kHead:
      return BoneShape{0.080f, 0.095f, 0.085f, 0.100f};
    case BodyPart::kClavicle:
      return round(0.046f, 0.050f);
    case BodyPart::kUpperArm:
      return round(0.050f, 0.040f);
    case BodyPart::kForearm:
      return round(0.040f, 0.030f);
    case BodyPart::kHand:
      return BoneShape{0.026f, 0.040f, 0.024f, 0.045f};  // fist-like
    case BodyPart::kFinger:
      return round(0.0105f, 0.0095f);
    case BodyPart::kThumb:
      return round(0.011f, 0.009f);
    case BodyPart::kThigh:
      return round(0.078f, 0.056f);
    case BodyPart::kShank:
      return round(0.054f, 0.040f);
    case BodyPart::kFoot:
      return BoneShape{0.042f, 0.040f, 0.040f, 0.030f};
    case BodyPart::kToe:
      return BoneShape{0.040f, 0.024f, 0.038f, 0.020f};
    case BodyPart::kOther: {
      const float r = std::clamp(0.2f * bone_length_m, 0.01f, 0.05f);
      return round(r, r);
    }
    case BodyPart::kNone:
      break;
  }
  return round(0, 0);
}

void part_colour(BodyPart part, float out_rgb[3]) {
  static constexpr float kSkin[3] = {0.97f, 0.80f, 0.66f};
  static constexpr float kShirt[3] = {0.26f, 0.56f, 0.92f};
  static constexpr float kTrousers[3] = {0.30f, 0.34f, 0.52f};
  static constexpr float kShoes[3] = {0.45f, 0.30f, 0.22f};
  const float* c = kShirt;
  switch (part) {
    case BodyPart::kHead:
    case BodyPart::kNeck:
    case BodyPart::kHand:
    case BodyPart::kFinger:
    case BodyPart::kThumb:
      c = kSkin;
      break;
    case BodyPart::kLowerTorso:
    case BodyPart::kPelvis:
    case BodyPart::kThigh:
    case BodyPart::kShank:
      c = kTrousers;
      break;
    case BodyPart::kFoot:
    case BodyPart::kToe:
      c = kShoes;
      break;
    default:
      break;
  }
  std::copy(c, c + 3, out_rgb);
}

}  // namespace kiosk::render
