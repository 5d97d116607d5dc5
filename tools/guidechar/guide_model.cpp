#include "guidechar/guide_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace kiosk::guidechar {
namespace {

// Palette cells of the texture (4 x 4 cells); each part takes its colour from one.
enum Cell { kSkin, kShirt, kTrousers, kShoes, kHair, kEyeWhite, kPupil, kMouth, kScarf, kGlove, kCellCount };

constexpr std::array<std::array<std::uint8_t, 3>, kCellCount> kPalette{{{236, 190, 160},
                                                                        {52, 110, 190},
                                                                        {38, 48, 82},
                                                                        {96, 62, 40},
                                                                        {70, 44, 30},
                                                                        {245, 245, 240},
                                                                        {24, 24, 30},
                                                                        {120, 30, 40},
                                                                        {250, 196, 40},
                                                                        {240, 240, 235}}};

Eigen::Vector2f cell_uv(Cell c, float shade01) {
  const int col = c % 4, row = c / 4;
  // Inside the cell, v runs over its vertical gradient (lighter at the top, away from the edge).
  return {(static_cast<float>(col) + 0.5f) / 4.0f, (static_cast<float>(row) + 0.15f + 0.7f * (1.0f - shade01)) / 4.0f};
}

class Builder {
 public:
  Builder(GuideModel& m, int segments) : m_(m), segments_(segments) {}

  int joint(const char* name) const {
    for (std::size_t j = 0; j < m_.joints.size(); ++j)
      if (m_.joints[j].name == name) return static_cast<int>(j);
    return -1;
  }
  const Eigen::Vector3f& at(int j) const { return m_.joints[static_cast<std::size_t>(j)].position_model; }

  // A tapered capsule from joint `owner`'s position to `end_joint`'s (or `end` when -1), owned
  // by `owner`, its first and last 15 % blending into the parent's and the end joint's bones.
  void limb(int owner, int end_joint, float r0, float r1, Cell cell, Eigen::Vector3f end = Eigen::Vector3f::Zero()) {
    const Eigen::Vector3f a = at(owner);
    const Eigen::Vector3f b = end_joint >= 0 ? at(end_joint) : end;
    const int parent = m_.joints[static_cast<std::size_t>(owner)].parent;
    capsule(a, b, r0, r1, cell, [&](const Eigen::Vector3f& p, GuideVertex& v) {
      const Eigen::Vector3f axis = b - a;
      const float t = (p - a).dot(axis) / axis.squaredNorm();
      const float to_parent = parent >= 0 ? std::clamp((0.15f - t) / 0.3f, 0.0f, 0.5f) : 0.0f;
      const float to_end = end_joint >= 0 ? std::clamp((t - 0.85f) / 0.3f, 0.0f, 0.5f) : 0.0f;
      v.joints = {static_cast<std::uint8_t>(owner), static_cast<std::uint8_t>(std::max(parent, 0)),
                  static_cast<std::uint8_t>(std::max(end_joint, 0)), 0};
      v.weights = {1.0f - to_parent - to_end, to_parent, to_end, 0.0f};
    });
  }

  // An ellipsoid moving rigidly with `owner`; returns its first vertex.
  std::size_t blob(int owner, const Eigen::Vector3f& centre, const Eigen::Vector3f& radii, Cell cell) {
    const std::size_t first = m_.vertices.size();
    const int rings = segments_ / 2 + 2;
    for (int i = 0; i <= rings; ++i) {
      const float lat = static_cast<float>(M_PI) * (static_cast<float>(i) / static_cast<float>(rings) - 0.5f);
      for (int k = 0; k <= segments_; ++k) {
        const float lon = 2.0f * static_cast<float>(M_PI) * static_cast<float>(k) / static_cast<float>(segments_);
        const Eigen::Vector3f unit(std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon));
        GuideVertex v;
        v.position = centre + unit.cwiseProduct(radii);
        v.normal = unit.cwiseQuotient(radii).normalized();
        v.uv = cell_uv(cell, 0.5f + 0.5f * unit.y());
        v.joints = {static_cast<std::uint8_t>(owner), 0, 0, 0};
        v.weights = {1, 0, 0, 0};
        m_.vertices.push_back(v);
      }
    }
    grid(first, rings, segments_);
    return first;
  }

 private:
  template <class Weigh>
  void capsule(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r0, float r1, Cell cell, Weigh weigh) {
    const Eigen::Vector3f axis = (b - a).normalized();
    const Eigen::Vector3f helper = std::fabs(axis.y()) < 0.9f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
    const Eigen::Vector3f u = axis.cross(helper).normalized(), w = axis.cross(u);
    const float length = (b - a).norm();
    const int cap = 3, body = std::max(2, static_cast<int>(length / 0.06f));
    const std::size_t first = m_.vertices.size();
    int rings = 0;
    auto ring = [&](const Eigen::Vector3f& centre, float radius, float along, float lateral, float shade) {
      for (int k = 0; k <= segments_; ++k) {
        const float lon = 2.0f * static_cast<float>(M_PI) * static_cast<float>(k) / static_cast<float>(segments_);
        const Eigen::Vector3f radial = u * std::cos(lon) + w * std::sin(lon);
        GuideVertex v;
        v.normal = (radial * lateral + axis * along).normalized();
        v.position = centre + v.normal * radius;
        v.uv = cell_uv(cell, shade);
        weigh(v.position, v);
        m_.vertices.push_back(v);
      }
      ++rings;
    };
    for (int i = 0; i <= cap; ++i) {  // the cap at a, from its pole
      const float th = static_cast<float>(M_PI) * 0.5f * (static_cast<float>(i) / static_cast<float>(cap) - 1.0f);
      ring(a, r0, std::sin(th), std::cos(th), 0.2f);
    }
    for (int i = 1; i < body; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(body);
      ring(a + (b - a) * t, r0 + (r1 - r0) * t, 0.0f, 1.0f, 0.2f + 0.6f * t);
    }
    for (int i = 0; i <= cap; ++i) {  // the cap at b, to its pole
      const float th = static_cast<float>(M_PI) * 0.5f * static_cast<float>(i) / static_cast<float>(cap);
      ring(b, r1, std::sin(th), std::cos(th), 0.8f);
    }
    grid(first, rings - 1, segments_);
  }

  // Triangles between consecutive rings of segments + 1 vertices, counter-clockwise outside.
  void grid(std::size_t first, int rings, int segments) {
    const auto stride = static_cast<std::uint32_t>(segments + 1);
    for (int i = 0; i < rings; ++i)
      for (int k = 0; k < segments; ++k) {
        const auto a =
            static_cast<std::uint32_t>(first) + static_cast<std::uint32_t>(i) * stride + static_cast<std::uint32_t>(k);
        const std::uint32_t b = a + stride;
        for (std::uint32_t idx : {a, a + 1, b + 1, a, b + 1, b}) m_.indices.push_back(idx);
      }
  }

  GuideModel& m_;
  int segments_;
};

void add(GuideModel& m, const char* name, const char* parent, Eigen::Vector3f p, bool humanoid = true) {
  int pi = -1;
  for (std::size_t j = 0; j < m.joints.size(); ++j)
    if (parent && m.joints[j].name == parent) pi = static_cast<int>(j);
  m.joints.push_back({name, pi, p, humanoid});
}

// The T-pose at 1.65 m, scaled to the requested height. x is the figure's left.
void skeleton(GuideModel& m, float s) {
  auto P = [s](float x, float y, float z) -> Eigen::Vector3f { return Eigen::Vector3f(x, y, z) * s; };
  add(m, "hips", nullptr, P(0, 0.92f, 0));
  add(m, "spine", "hips", P(0, 1.02f, 0));
  add(m, "chest", "spine", P(0, 1.16f, 0));
  add(m, "upperChest", "chest", P(0, 1.28f, 0));
  add(m, "neck", "upperChest", P(0, 1.40f, 0));
  add(m, "head", "neck", P(0, 1.46f, 0));
  add(m, "leftEye", "head", P(0.034f, 1.565f, 0.104f));
  add(m, "rightEye", "head", P(-0.034f, 1.565f, 0.104f));
  for (int side = 0; side < 2; ++side) {
    const float x = side == 0 ? 1.0f : -1.0f;
    const bool left = side == 0;
    auto n = [left](const char* bone) { return std::string(left ? "left" : "right") + bone; };
    const std::vector<std::string> names{n("Shoulder"), n("UpperArm"), n("LowerArm"), n("Hand"),
                                         n("UpperLeg"), n("LowerLeg"), n("Foot"),     n("Toes")};
    add(m, names[0].c_str(), "upperChest", P(x * 0.03f, 1.35f, 0));
    add(m, names[1].c_str(), names[0].c_str(), P(x * 0.17f, 1.35f, 0));
    add(m, names[2].c_str(), names[1].c_str(), P(x * 0.44f, 1.35f, 0));
    add(m, names[3].c_str(), names[2].c_str(), P(x * 0.69f, 1.35f, 0));
    add(m, names[4].c_str(), "hips", P(x * 0.09f, 0.87f, 0));
    add(m, names[5].c_str(), names[4].c_str(), P(x * 0.09f, 0.48f, 0));
    add(m, names[6].c_str(), names[5].c_str(), P(x * 0.09f, 0.09f, 0));
    add(m, names[7].c_str(), names[6].c_str(), P(x * 0.09f, 0.03f, 0.12f));
  }
  add(m, "rightIndexProximal", "rightHand", P(-0.785f, 1.35f, 0.012f));
  add(m, "rightIndexIntermediate", "rightIndexProximal", P(-0.828f, 1.35f, 0.012f));
  add(m, "rightIndexDistal", "rightIndexIntermediate", P(-0.856f, 1.35f, 0.012f));
  add(m, "rightIndexTip", "rightIndexDistal", P(-0.879f, 1.35f, 0.012f), false);
}

void body(GuideModel& m, Builder& b, float s) {
  auto J = [&b](const char* name) { return b.joint(name); };
  b.limb(J("hips"), J("spine"), 0.150f * s, 0.140f * s, kTrousers);
  b.limb(J("spine"), J("chest"), 0.140f * s, 0.150f * s, kShirt);
  b.limb(J("chest"), J("upperChest"), 0.155f * s, 0.165f * s, kShirt);
  b.limb(J("upperChest"), J("neck"), 0.160f * s, 0.085f * s, kShirt);
  b.limb(J("neck"), J("head"), 0.050f * s, 0.048f * s, kSkin);
  b.blob(J("neck"), b.at(J("neck")) + Eigen::Vector3f(0, -0.01f, 0.0f) * s, Eigen::Vector3f(0.085f, 0.03f, 0.075f) * s,
         kScarf);
  const Eigen::Vector3f head = b.at(J("head"));
  b.blob(J("head"), head + Eigen::Vector3f(0, 0.09f, 0.01f) * s, Eigen::Vector3f(0.105f, 0.12f, 0.105f) * s, kSkin);
  b.blob(J("head"), head + Eigen::Vector3f(0, 0.125f, -0.018f) * s, Eigen::Vector3f(0.112f, 0.09f, 0.108f) * s, kHair);
  for (const char* side : {"left", "right"}) {
    const std::string l(side);
    b.limb(J((l + "Shoulder").c_str()), J((l + "UpperArm").c_str()), 0.06f * s, 0.058f * s, kShirt);
    b.limb(J((l + "UpperArm").c_str()), J((l + "LowerArm").c_str()), 0.056f * s, 0.046f * s, kShirt);
    b.limb(J((l + "LowerArm").c_str()), J((l + "Hand").c_str()), 0.044f * s, 0.036f * s, kSkin);
    b.limb(J((l + "UpperLeg").c_str()), J((l + "LowerLeg").c_str()), 0.078f * s, 0.060f * s, kTrousers);
    b.limb(J((l + "LowerLeg").c_str()), J((l + "Foot").c_str()), 0.058f * s, 0.045f * s, kTrousers);
    const int foot = J((l + "Foot").c_str()), toes = J((l + "Toes").c_str());
    b.limb(foot, toes, 0.05f * s, 0.042f * s, kShoes);
    b.limb(toes, -1, 0.042f * s, 0.036f * s, kShoes, b.at(toes) + Eigen::Vector3f(0, 0, 0.05f) * s);
  }
  const int lh = J("leftHand");
  b.limb(lh, -1, 0.040f * s, 0.034f * s, kGlove, b.at(lh) + Eigen::Vector3f(0.095f, 0, 0) * s);
  const int rh = J("rightHand");
  b.limb(rh, J("rightIndexProximal"), 0.040f * s, 0.036f * s, kGlove);
  b.limb(J("rightIndexProximal"), J("rightIndexIntermediate"), 0.012f * s, 0.011f * s, kGlove);
  b.limb(J("rightIndexIntermediate"), J("rightIndexDistal"), 0.011f * s, 0.010f * s, kGlove);
  b.limb(J("rightIndexDistal"), -1, 0.010f * s, 0.009f * s, kGlove, b.at(J("rightIndexTip")));
  (void)m;
}

// Eyes (white on the head, pupils on the eye bones) and the mouth, with their morphs.
void face(GuideModel& m, Builder& b, float s) {
  const int head = b.joint("head");
  std::vector<std::pair<std::size_t, std::size_t>> eye_ranges;
  std::vector<float> eye_centre_y;
  for (const char* eye : {"leftEye", "rightEye"}) {
    const int e = b.joint(eye);
    const Eigen::Vector3f c = b.at(e);
    const std::size_t white = b.blob(head, c, Eigen::Vector3f(0.021f, 0.026f, 0.013f) * s, kEyeWhite);
    b.blob(e, c + Eigen::Vector3f(0, -0.002f, 0.009f) * s, Eigen::Vector3f(0.011f, 0.015f, 0.007f) * s, kPupil);
    eye_ranges.emplace_back(white, m.vertices.size());
    eye_centre_y.push_back(c.y());
  }
  const Eigen::Vector3f mouth_centre = b.at(head) + Eigen::Vector3f(0, 0.042f, 0.104f) * s;
  const float half_h = 0.005f * s;
  const std::size_t mouth = b.blob(head, mouth_centre, Eigen::Vector3f(0.026f * s, half_h, 0.011f * s), kMouth);
  m.mouth_open_deltas.assign(m.vertices.size(), Eigen::Vector3f::Zero());
  m.blink_deltas.assign(m.vertices.size(), Eigen::Vector3f::Zero());
  for (std::size_t v = mouth; v < m.vertices.size(); ++v) {
    const float below = std::clamp((mouth_centre.y() - m.vertices[v].position.y()) / half_h, 0.0f, 1.0f);
    const float above = std::clamp((m.vertices[v].position.y() - mouth_centre.y()) / half_h, 0.0f, 1.0f);
    m.mouth_open_deltas[v] = Eigen::Vector3f(0, -0.024f * s * below + 0.003f * s * above, 0);
  }
  for (std::size_t e = 0; e < eye_ranges.size(); ++e)
    for (std::size_t v = eye_ranges[e].first; v < eye_ranges[e].second; ++v)
      m.blink_deltas[v] = Eigen::Vector3f(0, (eye_centre_y[e] - m.vertices[v].position.y()) * 0.9f, 0);
}

void palette(GuideModel& m, bool grain) {
  const int px = m.texture_px, cell = px / 4;
  std::uint32_t noise = 12345u;
  m.texture_rgba.assign(static_cast<std::size_t>(px * px * 4), 255);
  for (int y = 0; y < px; ++y)
    for (int x = 0; x < px; ++x) {
      const int c = (y / cell) * 4 + x / cell;
      const auto base = kPalette[static_cast<std::size_t>(std::min(c, kCellCount - 1))];
      // Lighter towards the cell's top: the texture carries a soft vertical gradient.
      float shade = 1.08f - 0.16f * static_cast<float>(y % cell) / static_cast<float>(cell);
      if (grain) {
        noise = noise * 1664525u + 1013904223u;
        shade *= 0.94f + 0.12f * static_cast<float>(noise >> 24) / 255.0f;
      }
      for (int k = 0; k < 3; ++k)
        m.texture_rgba[static_cast<std::size_t>((y * px + x) * 4 + k)] = static_cast<std::uint8_t>(
            std::clamp(static_cast<float>(base[static_cast<std::size_t>(k)]) * shade, 0.0f, 255.0f));
    }
}

}  // namespace

GuideModel make_guide(const GuideOptions& options) {
  GuideModel m;
  const float s = options.height_m / 1.65f;
  skeleton(m, s);
  Builder b(m, options.segments);
  body(m, b, s);
  face(m, b, s);
  m.texture_px = std::max(4, options.texture_px / 4 * 4);
  palette(m, options.texture_grain);
  return m;
}

}  // namespace kiosk::guidechar
