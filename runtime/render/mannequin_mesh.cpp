#include "render/mannequin_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <glm/matrix.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "render/body_parts.hpp"

namespace kiosk::render {
namespace {

constexpr int kMaxJoints = 128;

// One tapered capsule: start and end centres, elliptical radii at both ends (side, depth) and
// the axial radius of each end cap. Axes: `axis` along the bone, `side` and `depth` across.
struct Capsule {
  Eigen::Vector3f start, end;
  Eigen::Vector3f side_axis, depth_axis;
  BoneShape shape;
  float axial_start, axial_end;
};

struct Emitter {
  MannequinMesh& mesh;
  int joint;
  std::uint8_t colour[4];

  void capsule(const Capsule& c, int segments, int cap_rings);
};

void Emitter::capsule(const Capsule& c, int segments, int cap_rings) {
  Eigen::Vector3f axis = c.end - c.start;
  if (axis.norm() < 1e-6f) axis = c.side_axis.cross(c.depth_axis);
  axis.normalize();
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  const int rings = 2 * (cap_rings + 1);
  for (int r = 0; r < rings; ++r) {
    const bool at_end = r > cap_rings;
    const int k = at_end ? r - (cap_rings + 1) : r;
    const float phi = static_cast<float>(std::numbers::pi / 2) *
                      (at_end ? static_cast<float>(k) / cap_rings : static_cast<float>(k) / cap_rings - 1.0f);
    const Eigen::Vector3f& centre = at_end ? c.end : c.start;
    const float rs = at_end ? c.shape.side_end_m : c.shape.side_start_m;
    const float rd = at_end ? c.shape.depth_end_m : c.shape.depth_start_m;
    const float ra = at_end ? c.axial_end : c.axial_start;
    for (int s = 0; s < segments; ++s) {
      const float theta = 2.0f * static_cast<float>(std::numbers::pi) * s / segments;
      const bool pole = at_end ? k == cap_rings : k == 0;  // exact, so the pole closes
      const float cp = pole ? 0.0f : std::cos(phi), sp = pole ? (at_end ? 1.0f : -1.0f) : std::sin(phi);
      const float ct = std::cos(theta), st = std::sin(theta);
      const Eigen::Vector3f p =
          centre + axis * (sp * ra) + c.side_axis * (cp * ct * rs) + c.depth_axis * (cp * st * rd);
      Eigen::Vector3f n =
          axis * (sp / std::max(ra, 1e-4f)) + c.side_axis * (cp * ct / rs) + c.depth_axis * (cp * st / rd);
      n.normalize();
      MannequinVertex v{};
      for (int i = 0; i < 3; ++i) {
        v.position_model[i] = p[i];
        v.normal_model[i] = n[i];
      }
      v.joints[0] = static_cast<std::uint8_t>(joint);
      v.weights[0] = 255;
      std::copy(colour, colour + 4, v.colour);
      mesh.vertices.push_back(v);
    }
  }
  // side x depth = axis-ish orientation decides the winding that faces outward.
  const bool flip = c.side_axis.cross(c.depth_axis).dot(axis) < 0;
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = first + r * segments + s;
      const std::uint32_t b = first + r * segments + (s + 1) % segments;
      const std::uint32_t cc = a + segments, d = b + segments;
      if (!flip) {
        mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, cc});
      } else {
        mesh.indices.insert(mesh.indices.end(), {a, d, b, a, cc, d});
      }
    }
  }
}

// Cross-section axes of a bone along `dir`: depth is the figure's forward made perpendicular
// to the bone, or up (+y) for bones that point forward (feet).
void cross_axes(const Eigen::Vector3f& dir, const Eigen::Vector3f& forward, Eigen::Vector3f& side,
                Eigen::Vector3f& depth) {
  Eigen::Vector3f ref = std::abs(dir.dot(forward)) > 0.8f ? Eigen::Vector3f::UnitY() : forward;
  depth = (ref - dir * dir.dot(ref)).normalized();
  side = depth.cross(dir).normalized();
}

BoneShape scaled(BoneShape s, float k) {
  return {s.side_start_m * k, s.depth_start_m * k, s.side_end_m * k, s.depth_end_m * k};
}

// Where the head was built: the mouth goes on its face once every bone is in the mesh.
struct HeadFrame {
  int joint = -1;
  Eigen::Vector3f centre, up, side, depth;
  float lower_axial_m = 0;  // the lower cap's radius along up
  float depth_m = 0;        // the face's distance from the centre at the cap's start
};

struct Builder {
  const Skeleton& sk;
  const MannequinOptions& opt;
  MannequinMesh& mesh;
  float floor_y = 0, scale = 1;
  bool has_fingers = false;
  Eigen::Vector3f forward = Eigen::Vector3f::UnitZ();
  HeadFrame face;

  Emitter emitter(int joint, BodyPart part) {
    float rgb[3];
    part_colour(part, rgb);
    Emitter e{mesh, joint, {}};
    for (int i = 0; i < 3; ++i) e.colour[i] = static_cast<std::uint8_t>(std::lround(rgb[i] * 255));
    // Fingers are about as thick as the outline: keep the outline from swallowing them.
    const bool small = part == BodyPart::kFinger || part == BodyPart::kThumb;
    e.colour[3] = small ? 90 : part == BodyPart::kHand ? 170 : 255;
    return e;
  }
  float height_frac(const Eigen::Vector3f& p) const { return (p.y() - floor_y) / mesh.standing_height_m; }
  void bone(int parent, int child);
  void head(int joint, const Eigen::Vector3f& top);
  void mouth();
  void pointing_hand(int joint, const Eigen::Vector3f& a, const Eigen::Vector3f& b);
};

void Builder::bone(int parent, int child) {
  const Eigen::Vector3f a = mesh.rest_positions_model[parent];
  const Eigen::Vector3f b = mesh.rest_positions_model[child];
  const float length = (b - a).norm();
  const BodyPart part = classify_bone(sk, parent, child);
  if (part == BodyPart::kNone || length < 1e-3f) return;
  if (part == BodyPart::kHead) return head(parent, b);
  if (part == BodyPart::kHand && !has_fingers && sk.is_end_site[child]) return pointing_hand(parent, a, b);
  const Eigen::Vector3f dir = (b - a) / length;
  Capsule c{a, b, {}, {}, scaled(bone_shape(part, height_frac(a), height_frac(b), length), scale), 0, 0};
  cross_axes(dir, forward, c.side_axis, c.depth_axis);
  c.axial_start = std::min(c.shape.side_start_m, c.shape.depth_start_m);
  c.axial_end = std::min(c.shape.side_end_m, c.shape.depth_end_m);
  // A bone that ends in an end site (fingertip, toe tip) stops exactly there.
  if (sk.is_end_site[child]) c.end = b - dir * std::min(c.axial_end, 0.5f * length);
  const bool small = part == BodyPart::kFinger || part == BodyPart::kThumb;
  const bool big = part == BodyPart::kTorso || part == BodyPart::kLowerTorso || part == BodyPart::kPelvis;
  emitter(parent, part)
      .capsule(c,
               small ? opt.small_segments
               : big ? opt.torso_segments
                     : opt.limb_segments,
               small ? 1
               : big ? 3
                     : 2);
}

void Builder::head(int joint, const Eigen::Vector3f& top) {
  const Eigen::Vector3f base = mesh.rest_positions_model[joint];
  const float half_height = std::max(0.5f * (top - base).norm(), 0.1f * scale);
  const Eigen::Vector3f up = (top - base).norm() > 1e-3f ? (top - base).normalized() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f centre = base + up * half_height + forward * (0.01f * scale);
  const BoneShape shape = scaled(bone_shape(BodyPart::kHead, 0, 0, 0), scale);
  Capsule c{centre - up * 0.01f * scale, centre + up * 0.01f * scale, {}, {}, shape,
            half_height - 0.01f * scale, half_height - 0.01f * scale};
  cross_axes(up, forward, c.side_axis, c.depth_axis);
  emitter(joint, BodyPart::kHead).capsule(c, opt.torso_segments + 2, 5);
  face = {joint, centre, up, c.side_axis, c.depth_axis, c.axial_start, shape.depth_start_m};
  // Eyes, so that the direction the guide looks in reads from across the room.
  Emitter eyes = emitter(joint, BodyPart::kHead);
  const std::uint8_t dark[4] = {40, 32, 30, 0};  // no outline around the eyes
  std::copy(dark, dark + 4, eyes.colour);
  for (float side : {-1.0f, 1.0f}) {
    const Eigen::Vector3f p = centre + c.depth_axis * (0.9f * shape.depth_start_m) +
                              c.side_axis * (side * 0.034f * scale) + up * (0.012f * scale);
    const float r = 0.012f * scale;
    Capsule e{p, p + c.depth_axis * 1e-4f, c.side_axis, up, {r, r, r, r}, r, r};
    eyes.capsule(e, opt.small_segments, 2);
  }
}

// The mouth, last in the index buffer: a flat dark ellipsoid half sunk into the face, 4.5 cm
// below the head's centre (the eyes are 1.2 cm above it), 4.4 cm wide and 2.8 cm tall wide open.
void Builder::mouth() {
  if (face.joint < 0) return;
  const float below = 0.045f * scale, half_width = 0.022f * scale, half_height = 0.014f * scale;
  const float half_depth = 0.006f * scale;
  // The face's depth at that height on the ellipsoidal lower cap (its cylinder is 1 cm tall).
  const float k = std::clamp((below - 0.01f * scale) / face.lower_axial_m, 0.0f, 0.95f);
  const float surface = face.depth_m * std::sqrt(1.0f - k * k);
  const Eigen::Vector3f p = face.centre - face.up * below + face.depth * (surface - 0.3f * half_depth);
  mesh.mouth.joint = face.joint;
  mesh.mouth.upper_lip_model = p + face.up * half_height;
  mesh.mouth.up_model = face.up;
  mesh.mouth.first_index = static_cast<std::uint32_t>(mesh.indices.size());
  Emitter lips = emitter(face.joint, BodyPart::kHead);
  const std::uint8_t dark[4] = {70, 22, 28, 0};  // no outline around the mouth
  std::copy(dark, dark + 4, lips.colour);
  Capsule m{p - face.depth * 1e-4f,
            p,
            face.side,
            face.up,
            {half_width, half_height, half_width, half_height},
            half_depth,
            half_depth};
  lips.capsule(m, opt.limb_segments + 2, 2);
  mesh.mouth.index_count = static_cast<std::uint32_t>(mesh.indices.size()) - mesh.mouth.first_index;
}

// A hand bone with no finger joints (e.g. Bandai-Namco: Hand -> End Site): a palm on the first
// half and an extended index finger to the end site, the tip the motion data points with.
void Builder::pointing_hand(int joint, const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float length = (b - a).norm();
  const Eigen::Vector3f dir = (b - a) / length;
  Capsule palm{a, a + dir * (0.5f * length), {}, {}, scaled(bone_shape(BodyPart::kHand, 0, 0, 0), scale), 0, 0};
  cross_axes(dir, forward, palm.side_axis, palm.depth_axis);
  palm.axial_start = palm.shape.side_start_m;
  palm.axial_end = palm.shape.depth_end_m * 0.8f;
  emitter(joint, BodyPart::kHand).capsule(palm, opt.limb_segments, 2);
  const BoneShape f = scaled(bone_shape(BodyPart::kFinger, 0, 0, 0), scale);
  Capsule finger{a + dir * (0.45f * length),
                 b - dir * f.side_end_m,
                 palm.side_axis,
                 palm.depth_axis,
                 f,
                 f.side_start_m,
                 f.side_end_m};
  emitter(joint, BodyPart::kFinger).capsule(finger, opt.small_segments, 1);
}

// The horizontal direction the feet point in (ankle -> toe), or +z.
Eigen::Vector3f facing(const Skeleton& sk, const std::vector<Eigen::Vector3f>& p) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int j = 1; j < sk.joint_count(); ++j) {
    if (classify_bone(sk, sk.parents[j], j) != BodyPart::kFoot) continue;
    Eigen::Vector3f d = p[j] - p[sk.parents[j]];
    d.y() = 0;
    if (d.norm() > 1e-4f) sum += d.normalized();
  }
  return sum.norm() > 0.5f ? Eigen::Vector3f(sum.normalized()) : Eigen::Vector3f::UnitZ();
}

}  // namespace

Result<MannequinMesh> build_mannequin(const Skeleton& skeleton, const MannequinOptions& options, const BindPose* bind) {
  if (Status s = skeleton.validate(); !s) return make_error("mannequin: " + s.error().message);
  const int n = skeleton.joint_count();
  if (n > kMaxJoints)
    return make_error("mannequin: " + std::to_string(n) + " joints; the skinning buffer holds " +
                      std::to_string(kMaxJoints));
  MannequinMesh mesh;
  if (bind != nullptr) {
    if (bind->positions_model.size() != static_cast<std::size_t>(n) ||
        bind->rotations_model.size() != static_cast<std::size_t>(n))
      return make_error("mannequin: the bind pose has " + std::to_string(bind->positions_model.size()) +
                        " joints, the skeleton " + std::to_string(n));
    mesh.rest_positions_model.assign(bind->positions_model.begin(), bind->positions_model.end());
    mesh.rest_rotations_model.assign(bind->rotations_model.begin(), bind->rotations_model.end());
  } else {
    mesh.rest_positions_model.resize(n);
    mesh.rest_rotations_model.resize(n);
    std::vector<Eigen::Quaternionf> identity(n, Eigen::Quaternionf::Identity());
    local_to_model(skeleton, PoseView{Eigen::Vector3f::Zero(), identity}, mesh.rest_positions_model,
                   mesh.rest_rotations_model);
  }
  float min_y = mesh.rest_positions_model[0].y(), max_y = min_y;
  for (const auto& p : mesh.rest_positions_model) {
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  mesh.standing_height_m = max_y - min_y;
  if (!(mesh.standing_height_m > 0.2f))
    return make_error("mannequin: the figure is " + std::to_string(mesh.standing_height_m) +
                      " m tall; expected a standing figure in metres (pass a standing bind pose)");
  Builder builder{skeleton, options, mesh, min_y, mesh.standing_height_m / 1.70f, false};
  builder.forward = facing(skeleton, mesh.rest_positions_model);
  for (int j = 1; j < n; ++j)
    builder.has_fingers |= classify_bone(skeleton, skeleton.parents[j], j) == BodyPart::kFinger;
  for (int j = 1; j < n; ++j) builder.bone(skeleton.parents[j], j);
  builder.mouth();
  return mesh;
}

glm::mat4 mouth_matrix(const MannequinMouth& mouth, float openness) {
  const float open = std::clamp(openness, 0.0f, 1.0f);
  const float height = mouth.closed_fraction + (1.0f - mouth.closed_fraction) * open;
  const glm::vec3 u = to_glm(mouth.up_model), lip = to_glm(mouth.upper_lip_model);
  const glm::mat3 scale = glm::mat3(1.0f) + (height - 1.0f) * glm::outerProduct(u, u);
  glm::mat4 m(scale);
  m[3] = glm::vec4(lip - scale * lip, 1.0f);
  return m;
}

}  // namespace kiosk::render
