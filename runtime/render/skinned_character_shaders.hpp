// GLSL ES 3.00 sources of a compiled character (runtime/character): the mannequin's linear-blend
// skinning from the Joints uniform block (std140, kMaxSkinJoints) with two morph targets
// applied before it (the mouth's "aa" and "blink", their weights as uniforms), a base colour
// texture times the vertex colour, and the mannequin's half-Lambert + rim shading. The outline
// pass reuses the mannequin's flat outline shader (character_shaders.hpp).
#pragma once

namespace kiosk::render {

inline constexpr const char* kSkinnedVertexShader = R"(#version 300 es
layout(std140) uniform Joints { mat4 u_skin[128]; };
uniform mat4 u_wall_to_clip;
uniform vec2 u_morph_weights;
uniform float u_outline_m;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uvec4 a_joints;
layout(location = 3) in vec4 a_weights;
layout(location = 4) in vec4 a_colour;
layout(location = 5) in vec2 a_uv;
layout(location = 6) in vec3 a_morph_mouth;
layout(location = 7) in vec3 a_morph_blink;
out vec3 v_normal;
out vec3 v_colour;
out vec2 v_uv;
void main() {
  mat4 skin = u_skin[a_joints.x] * a_weights.x;
  if (a_weights.y > 0.0) skin += u_skin[a_joints.y] * a_weights.y;
  if (a_weights.z > 0.0) skin += u_skin[a_joints.z] * a_weights.z;
  if (a_weights.w > 0.0) skin += u_skin[a_joints.w] * a_weights.w;
  vec3 local = a_position + a_morph_mouth * u_morph_weights.x + a_morph_blink * u_morph_weights.y;
  vec3 n = normalize(mat3(skin) * a_normal);
  vec3 p = (skin * vec4(local, 1.0)).xyz + n * u_outline_m;
  v_normal = n;
  v_colour = a_colour.rgb;
  v_uv = a_uv;
  gl_Position = u_wall_to_clip * vec4(p, 1.0);
}
)";

inline constexpr const char* kSkinnedFragmentShader = R"(#version 300 es
precision mediump float;
uniform sampler2D u_texture;
uniform vec3 u_rim_rgb;
uniform float u_rim_strength;
uniform float u_shadow_level;
uniform vec3 u_light_dir;
in vec3 v_normal;
in vec3 v_colour;
in vec2 v_uv;
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_normal);
  float wrap = dot(n, u_light_dir) * 0.5 + 0.5;
  float light = mix(u_shadow_level, 1.0, wrap * wrap);
  float facing = clamp(n.z, 0.0, 1.0);
  float away = 1.0 - facing;
  float rim = away * away * away * u_rim_strength;
  vec3 base = v_colour * texture(u_texture, v_uv).rgb;
  o_colour = vec4(min(base * light + u_rim_rgb * rim, vec3(1.0)), 1.0);
}
)";

}  // namespace kiosk::render
