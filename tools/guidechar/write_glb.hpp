// GuideModel -> a binary glTF 2.0 file through TinyGLTF's writer: one skinned mesh with two
// morph targets (named in mesh.extras.targetNames), a palette texture (PNG), and the humanoid
// map and expressions as a VRM 1.0 (`VRMC_vrm`) or VRM 0.x (`VRM`, facing -z as 0.x does)
// extension, or none (plain glTF: the joint names are VRM's, which charc also reads).
#pragma once

#include <string>

#include "core/result.hpp"
#include "guidechar/guide_model.hpp"

namespace kiosk::guidechar {

enum class GlbFlavour { kVrm1, kVrm0, kPlain };

Status write_glb(const GuideModel& model, GlbFlavour flavour, const std::string& path);

}  // namespace kiosk::guidechar
