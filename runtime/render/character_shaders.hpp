// GLSL ES 3.00 sources of the character: linear-blend skinning from a uniform block of joint
// matrices (std140, kMaxSkinJoints), world -> projector clip through the wall homography,
// a model-space pre-transform (identity, or the mouth's opening for the mouth's draw),
// half-Lambert key light + fill per body-part colour, a rim term from the view direction (the
// orthographic view looks along -z, so the rim is where the normal turns away from +z), and
// an outline pass that extrudes along the normal and writes a flat colour. The vertex shader
// also hands on where a point lies on the wall (v_wall; body_over_board's fragment shaders
// read it, these do not).
#pragma once

namespace kiosk::render {

inline constexpr int kMaxSkinJoints = 128;

inline constexpr const char* kCharacterVertexShader = R"(#version 300 es
layout(std140) uniform Joints { mat4 u_skin[128]; };
uniform mat4 u_wall_to_clip;
uniform mat4 u_model_pre;
uniform float u_outline_m;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uvec4 a_joints;
layout(location = 3) in vec4 a_weights;
layout(location = 4) in vec4 a_colour;
out vec3 v_normal;
out vec3 v_colour;
out vec2 v_wall;
void main() {
  mat4 skin = u_skin[a_joints.x] * a_weights.x;
  if (a_weights.y > 0.0) skin += u_skin[a_joints.y] * a_weights.y;
  if (a_weights.z > 0.0) skin += u_skin[a_joints.z] * a_weights.z;
  if (a_weights.w > 0.0) skin += u_skin[a_joints.w] * a_weights.w;
  vec3 n = normalize(mat3(skin) * a_normal);
  vec3 p = (skin * (u_model_pre * vec4(a_position, 1.0))).xyz + n * (u_outline_m * a_colour.a);
  v_normal = n;
  v_colour = a_colour.rgb;
  v_wall = p.xy;
  gl_Position = u_wall_to_clip * vec4(p, 1.0);
}
)";

inline constexpr const char* kCharacterFragmentShader = R"(#version 300 es
precision mediump float;
uniform vec3 u_rim_rgb;
uniform float u_rim_strength;
uniform float u_shadow_level;
uniform vec3 u_light_dir;
in vec3 v_normal;
in vec3 v_colour;
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_normal);
  float wrap = dot(n, u_light_dir) * 0.5 + 0.5;
  float light = mix(u_shadow_level, 1.0, wrap * wrap);
  float facing = clamp(n.z, 0.0, 1.0);
  float away = 1.0 - facing;
  float rim = away * away * away * u_rim_strength;
  vec3 c = v_colour * light + u_rim_rgb * rim;
  o_colour = vec4(min(c, vec3(1.0)), 1.0);
}
)";

// The outline pass: a flat colour (its own program, so it pays nothing for the lighting).
inline constexpr const char* kOutlineFragmentShader = R"(#version 300 es
precision mediump float;
uniform vec3 u_outline_rgb;
in vec3 v_normal;
in vec3 v_colour;
out vec4 o_colour;
void main() { o_colour = vec4(u_outline_rgb, 1.0); }
)";

}  // namespace kiosk::render
