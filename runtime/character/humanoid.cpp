#include "character/humanoid.hpp"

#include <array>
#include <cctype>
#include <string>

namespace kiosk::character {
namespace {

using B = HumanBone;

constexpr std::array<std::string_view, kHumanBoneCount> kVrmNames{"hips",
                                                                  "spine",
                                                                  "chest",
                                                                  "upperChest",
                                                                  "neck",
                                                                  "head",
                                                                  "leftEye",
                                                                  "rightEye",
                                                                  "jaw",
                                                                  "leftUpperLeg",
                                                                  "leftLowerLeg",
                                                                  "leftFoot",
                                                                  "leftToes",
                                                                  "rightUpperLeg",
                                                                  "rightLowerLeg",
                                                                  "rightFoot",
                                                                  "rightToes",
                                                                  "leftShoulder",
                                                                  "leftUpperArm",
                                                                  "leftLowerArm",
                                                                  "leftHand",
                                                                  "rightShoulder",
                                                                  "rightUpperArm",
                                                                  "rightLowerArm",
                                                                  "rightHand",
                                                                  "leftThumbMetacarpal",
                                                                  "leftThumbProximal",
                                                                  "leftThumbDistal",
                                                                  "leftIndexProximal",
                                                                  "leftIndexIntermediate",
                                                                  "leftIndexDistal",
                                                                  "leftMiddleProximal",
                                                                  "leftMiddleIntermediate",
                                                                  "leftMiddleDistal",
                                                                  "leftRingProximal",
                                                                  "leftRingIntermediate",
                                                                  "leftRingDistal",
                                                                  "leftLittleProximal",
                                                                  "leftLittleIntermediate",
                                                                  "leftLittleDistal",
                                                                  "rightThumbMetacarpal",
                                                                  "rightThumbProximal",
                                                                  "rightThumbDistal",
                                                                  "rightIndexProximal",
                                                                  "rightIndexIntermediate",
                                                                  "rightIndexDistal",
                                                                  "rightMiddleProximal",
                                                                  "rightMiddleIntermediate",
                                                                  "rightMiddleDistal",
                                                                  "rightRingProximal",
                                                                  "rightRingIntermediate",
                                                                  "rightRingDistal",
                                                                  "rightLittleProximal",
                                                                  "rightLittleIntermediate",
                                                                  "rightLittleDistal"};

B at(int i) { return static_cast<B>(i); }
int idx(B b) { return static_cast<int>(b); }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool starts(const std::string& s, std::string_view p) { return s.rfind(p, 0) == 0; }
bool ends(const std::string& s, std::string_view p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}
bool has(const std::string& s, std::string_view w) { return s.find(w) != std::string::npos; }

enum class Side { kCentre, kLeft, kRight };

struct Parsed {
  Side side = Side::kCentre;
  std::string base;  // lower case, without side, separators and digits
  int number = 0;    // trailing digits ("index_02" -> 2, "Spine1" -> 1), 0 when none
};

Parsed parse_name(std::string_view raw) {
  std::string n = lower(raw.substr(raw.rfind(':') == std::string_view::npos ? 0 : raw.rfind(':') + 1));
  Parsed p;
  for (std::string_view l : {"_l", ".l", "_left", " l"})
    if (ends(n, l)) p.side = Side::kLeft, n.resize(n.size() - l.size());
  for (std::string_view r : {"_r", ".r", "_right", " r"})
    if (p.side == Side::kCentre && ends(n, r)) p.side = Side::kRight, n.resize(n.size() - r.size());
  if (p.side == Side::kCentre) {
    if (starts(n, "left")) p.side = Side::kLeft, n.erase(0, 4);
    else if (starts(n, "right")) p.side = Side::kRight, n.erase(0, 5);
    else if (starts(n, "l_")) p.side = Side::kLeft, n.erase(0, 2);
    else if (starts(n, "r_")) p.side = Side::kRight, n.erase(0, 2);
  }
  std::string digits;
  for (char c : n) {
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
    else if (std::isalpha(static_cast<unsigned char>(c))) p.base += c, digits.clear();
  }
  if (!digits.empty() && digits.size() < 4) p.number = std::stoi(digits);
  return p;
}

// Joints that are helpers, not bones a capture drives.
bool helper(const std::string& base) {
  for (std::string_view w : {"end", "leaf", "twist", "ik", "pole", "roll", "target", "nub"})
    if (has(base, w)) return true;
  return false;
}

B sided(Side side, B left, B right) { return side == Side::kLeft ? left : right; }

// A finger's role from its base name and phalanx number (1-based).
std::optional<B> finger(const Parsed& p) {
  struct Finger {
    std::string_view word;
    B left_first, right_first;
  };
  static constexpr std::array<Finger, 6> kFingers{{{"thumb", B::kLeftThumbMetacarpal, B::kRightThumbMetacarpal},
                                                   {"index", B::kLeftIndexProximal, B::kRightIndexProximal},
                                                   {"middle", B::kLeftMiddleProximal, B::kRightMiddleProximal},
                                                   {"ring", B::kLeftRingProximal, B::kRightRingProximal},
                                                   {"pinky", B::kLeftLittleProximal, B::kRightLittleProximal},
                                                   {"little", B::kLeftLittleProximal, B::kRightLittleProximal}}};
  for (const auto& f : kFingers) {
    if (!has(p.base, f.word)) continue;
    int phalanx = p.number == 0 ? 1 : p.number;
    if (p.number == 0) {  // VRM-style words instead of numbers
      const bool thumb = f.word == "thumb";
      if (has(p.base, "metacarpal")) phalanx = 1;
      if (has(p.base, "proximal")) phalanx = thumb ? 2 : 1;
      if (has(p.base, "intermediate")) phalanx = 2;
      if (has(p.base, "distal")) phalanx = 3;
    }
    if (phalanx > 3) return std::nullopt;  // Mixamo's 4th is the tip
    return at(idx(sided(p.side, f.left_first, f.right_first)) + phalanx - 1);
  }
  return std::nullopt;
}

std::optional<B> sided_role(const Parsed& p, bool shoulder_is_clavicle) {
  if (auto f = finger(p)) return f;
  const std::string& b = p.base;
  auto pick = [&](B l, B r) { return sided(p.side, l, r); };
  if (b == "eye") return pick(B::kLeftEye, B::kRightEye);
  if (b == "collar" || b == "clavicle" || (b == "shoulder" && shoulder_is_clavicle))
    return pick(B::kLeftShoulder, B::kRightShoulder);
  if (b == "upperarm" || b == "arm" || b == "shoulder") return pick(B::kLeftUpperArm, B::kRightUpperArm);
  if (b == "lowerarm" || b == "forearm" || b == "elbow") return pick(B::kLeftLowerArm, B::kRightLowerArm);
  if (b == "hand" || b == "wrist") return pick(B::kLeftHand, B::kRightHand);
  if (b == "upleg" || b == "upperleg" || b == "thigh" || b == "hip") return pick(B::kLeftUpperLeg, B::kRightUpperLeg);
  if (b == "leg" || b == "lowerleg" || b == "knee" || b == "calf" || b == "shin")
    return pick(B::kLeftLowerLeg, B::kRightLowerLeg);
  if (b == "foot" || b == "ankle") return pick(B::kLeftFoot, B::kRightFoot);
  if (b == "toe" || b == "toes" || b == "toebase" || b == "ball") return pick(B::kLeftToes, B::kRightToes);
  return std::nullopt;
}

bool spine_like(const std::string& b) {
  return b == "spine" || b == "chest" || b == "upperchest" || b == "lowerback" || b == "back" || b == "torso" ||
         b == "abdomen";
}

}  // namespace

std::string_view vrm_name(HumanBone bone) { return kVrmNames[static_cast<std::size_t>(idx(bone))]; }

std::optional<HumanBone> from_vrm_name(std::string_view name, bool vrm0) {
  if (vrm0) {
    // VRM 0.x counts the thumb from its proximal bone: Proximal, Intermediate, Distal.
    for (std::string_view side : {"left", "right"}) {
      const std::string s(side);
      const B first = side == "left" ? B::kLeftThumbMetacarpal : B::kRightThumbMetacarpal;
      if (name == s + "ThumbProximal") return first;
      if (name == s + "ThumbIntermediate") return at(idx(first) + 1);
      if (name == s + "ThumbDistal") return at(idx(first) + 2);
    }
  }
  for (int i = 0; i < kHumanBoneCount; ++i)
    if (kVrmNames[static_cast<std::size_t>(i)] == name) return at(i);
  return std::nullopt;
}

Eigen::Vector3f canonical_direction(HumanBone bone) {
  switch (bone) {
    case B::kHips:
    case B::kSpine:
    case B::kChest:
    case B::kUpperChest:
    case B::kNeck:
    case B::kHead:
      return Eigen::Vector3f::UnitY();
    case B::kLeftEye:
    case B::kRightEye:
    case B::kJaw:
    case B::kLeftFoot:
    case B::kRightFoot:
    case B::kLeftToes:
    case B::kRightToes:
      return Eigen::Vector3f::UnitZ();
    case B::kLeftShoulder:
      return Eigen::Vector3f::UnitX();
    case B::kRightShoulder:
      return -Eigen::Vector3f::UnitX();
    default:
      return -Eigen::Vector3f::UnitY();  // arms, hands, fingers, legs hang down
  }
}

std::span<const HumanBone> direction_children(HumanBone bone) {
  static const std::array<B, 4> hips{B::kSpine, B::kChest, B::kUpperChest, B::kNeck};
  static const std::array<B, 3> spine{B::kChest, B::kUpperChest, B::kNeck};
  static const std::array<B, 2> chest{B::kUpperChest, B::kNeck};
  static const std::array<B, 1> upper_chest{B::kNeck}, neck{B::kHead};
  static const std::array<B, 1> lul{B::kLeftLowerLeg}, lll{B::kLeftFoot}, lf{B::kLeftToes};
  static const std::array<B, 1> rul{B::kRightLowerLeg}, rll{B::kRightFoot}, rf{B::kRightToes};
  static const std::array<B, 1> ls{B::kLeftUpperArm}, lua{B::kLeftLowerArm}, lla{B::kLeftHand};
  static const std::array<B, 1> rs{B::kRightUpperArm}, rua{B::kRightLowerArm}, rla{B::kRightHand};
  static const std::array<B, 2> lh{B::kLeftMiddleProximal, B::kLeftIndexProximal};
  static const std::array<B, 2> rh{B::kRightMiddleProximal, B::kRightIndexProximal};
  switch (bone) {
    case B::kHips:
      return hips;
    case B::kSpine:
      return spine;
    case B::kChest:
      return chest;
    case B::kUpperChest:
      return upper_chest;
    case B::kNeck:
      return neck;
    case B::kLeftUpperLeg:
      return lul;
    case B::kLeftLowerLeg:
      return lll;
    case B::kLeftFoot:
      return lf;
    case B::kRightUpperLeg:
      return rul;
    case B::kRightLowerLeg:
      return rll;
    case B::kRightFoot:
      return rf;
    case B::kLeftShoulder:
      return ls;
    case B::kLeftUpperArm:
      return lua;
    case B::kLeftLowerArm:
      return lla;
    case B::kLeftHand:
      return lh;
    case B::kRightShoulder:
      return rs;
    case B::kRightUpperArm:
      return rua;
    case B::kRightLowerArm:
      return rla;
    case B::kRightHand:
      return rh;
    default:
      return {};
  }
}

std::vector<int> roles_from_names(const Skeleton& skeleton) {
  const int n = skeleton.joint_count();
  std::vector<Parsed> parsed;
  for (const auto& name : skeleton.names) parsed.push_back(parse_name(name));
  // CMU and Mixamo call the clavicle "Shoulder" and the upper arm "Arm" (VRM names: UpperArm);
  // the project's capture calls the upper arm "Shoulder" and has no "Arm".
  bool has_arm = false;
  for (const auto& p : parsed)
    has_arm = has_arm || (p.side != Side::kCentre && (p.base == "arm" || p.base == "upperarm"));
  std::vector<int> roles(static_cast<std::size_t>(n), -1);
  std::array<bool, kHumanBoneCount> taken{};
  int spine_seen = 0, neck_seen = 0;
  auto give = [&](int j, B b) {
    if (taken[static_cast<std::size_t>(idx(b))]) return;
    taken[static_cast<std::size_t>(idx(b))] = true;
    roles[static_cast<std::size_t>(j)] = idx(b);
  };
  for (int j = 0; j < n; ++j) {
    const Parsed& p = parsed[static_cast<std::size_t>(j)];
    if (skeleton.is_end_site[static_cast<std::size_t>(j)] || helper(p.base)) continue;
    if (p.side != Side::kCentre) {
      if (auto r = sided_role(p, has_arm)) give(j, *r);
      continue;
    }
    if (p.base == "hips" || p.base == "pelvis" || p.base == "hip") give(j, B::kHips);
    else if (spine_like(p.base) && spine_seen < 3) give(j, at(idx(B::kSpine) + spine_seen++));
    else if (p.base == "neck" && neck_seen++ == 0) give(j, B::kNeck);
    else if (p.base == "head") give(j, B::kHead);
    else if (p.base == "jaw") give(j, B::kJaw);
  }
  return roles;
}

std::vector<int> joints_by_role(std::span<const int> roles) {
  std::vector<int> out(static_cast<std::size_t>(kHumanBoneCount), -1);
  for (std::size_t j = 0; j < roles.size(); ++j)
    if (roles[j] >= 0 && roles[j] < kHumanBoneCount && out[static_cast<std::size_t>(roles[j])] < 0)
      out[static_cast<std::size_t>(roles[j])] = static_cast<int>(j);
  return out;
}

std::vector<Eigen::Quaternionf> rest_differences(const Skeleton& skeleton, std::span<const int> roles,
                                                 std::span<const Eigen::Vector3f> model_positions) {
  const auto by_role = joints_by_role(roles);
  const int n = skeleton.joint_count();
  std::vector<Eigen::Quaternionf> out(static_cast<std::size_t>(n), Eigen::Quaternionf::Identity());
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.parents[static_cast<std::size_t>(j)];
    if (parent >= 0) out[static_cast<std::size_t>(j)] = out[static_cast<std::size_t>(parent)];
    const int role = roles[static_cast<std::size_t>(j)];
    if (role < 0) continue;
    for (B child : direction_children(at(role))) {
      const int c = by_role[static_cast<std::size_t>(idx(child))];
      if (c < 0) continue;
      const Eigen::Vector3f dir =
          model_positions[static_cast<std::size_t>(c)] - model_positions[static_cast<std::size_t>(j)];
      if (dir.norm() < 1e-5f) continue;
      out[static_cast<std::size_t>(j)] =
          Eigen::Quaternionf::FromTwoVectors(dir.normalized(), canonical_direction(at(role)));
      break;
    }
  }
  return out;
}

}  // namespace kiosk::character
