#include "charc/report_json.hpp"

#include <nlohmann/json.hpp>

#include "character/humanoid.hpp"

namespace kiosk::charc {
namespace {

const char* kind_name(character::SourceKind k) {
  switch (k) {
    case character::SourceKind::kVrm0:
      return "vrm0";
    case character::SourceKind::kVrm1:
      return "vrm1";
    default:
      return "gltf";
  }
}

const char* morph_role_name(character::MorphRole r) {
  static const char* kNames[] = {"other", "aa", "ih", "ou", "ee", "oh", "blink", "blinkLeft", "blinkRight"};
  const auto i = static_cast<std::size_t>(r);
  return i < std::size(kNames) ? kNames[i] : "other";
}

std::string joint_name(const CharacterSource& s, int j) {
  return j < 0 ? std::string() : s.joints[static_cast<std::size_t>(j)].name;
}

}  // namespace

std::string report_json(const CharacterSource& s, std::size_t blob_bytes, double seconds) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["source"] = kind_name(s.kind);
  j["joints"] = s.joints.size();
  j["vertices"] = s.vertices.size();
  j["triangles"] = s.indices.size() / 3;
  j["submeshes"] = s.submeshes.size();
  j["standing_height_m"] = s.standing_height_m;
  j["fingertip"] = joint_name(s, s.fingertip_joint);
  j["head"] = joint_name(s, s.head_joint);
  j["eyes"] = {joint_name(s, s.left_eye_joint), joint_name(s, s.right_eye_joint)};
  auto& roles = j["humanoid"] = nlohmann::ordered_json::object();
  for (const auto& jt : s.joints)
    if (jt.role >= 0) roles[std::string(character::vrm_name(static_cast<character::HumanBone>(jt.role)))] = jt.name;
  j["textures"] = nlohmann::ordered_json::array();
  for (const auto& t : s.textures)
    j["textures"].push_back({{"name", t.name}, {"width", t.width}, {"height", t.height}});
  j["morphs"] = nlohmann::ordered_json::array();
  for (const auto& m : s.morphs)
    j["morphs"].push_back({{"name", m.name}, {"role", morph_role_name(m.role)}, {"vertices", m.deltas.size()}});
  j["vertices_with_more_than_4_weights"] = s.influences_dropped;
  j["warnings"] = s.warnings;
  j["blob_bytes"] = blob_bytes;
  j["seconds"] = seconds;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace kiosk::charc
