#include "hal/display_kms/mounting_blit.hpp"

#include <string>

#include "hal/display_kms/mounting.hpp"

namespace kiosk::hal::kms {
namespace {

constexpr const char* kVertex = R"(#version 300 es
layout(location = 0) in vec2 clip;
layout(location = 1) in vec2 uv;
out vec2 v_uv;
void main() { v_uv = uv; gl_Position = vec4(clip, 0.0, 1.0); }
)";

constexpr const char* kFragment = R"(#version 300 es
precision mediump float;
uniform sampler2D image;
in vec2 v_uv;
out vec4 color;
void main() { color = texture(image, v_uv); }
)";

Result<GLuint> compile(GLenum type, const char* source) {
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  char log[512] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  glDeleteShader(shader);
  return make_error(std::string("display kms: mounting blit shader: ") + log);
}

}  // namespace

Status MountingBlit::create(const Mounting& mounting, DisplaySize logical) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, logical.width_px, logical.height_px);
  // Same size both ways: every scanout pixel takes exactly one logical pixel.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, logical.width_px, logical.height_px);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return make_error("display kms: mounting FBO incomplete");
  auto vs = compile(GL_VERTEX_SHADER, kVertex);
  if (!vs) return vs.error();
  auto fs = compile(GL_FRAGMENT_SHADER, kFragment);
  if (!fs) return fs.error();
  program_ = glCreateProgram();
  glAttachShader(program_, *vs);
  glAttachShader(program_, *fs);
  glLinkProgram(program_);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint linked = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &linked);
  if (!linked) return make_error("display kms: mounting blit program does not link");
  const auto quad = blit_quad(mounting);
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(BlitVertex), nullptr);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(BlitVertex), reinterpret_cast<const void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return make_error("display kms: mounting blit setup failed (GL error " + std::to_string(e) + ")");
  return {};
}

void MountingBlit::destroy() {
  if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
  if (program_ != 0) glDeleteProgram(program_);
  if (fbo_ != 0) glDeleteFramebuffers(1, &fbo_);
  if (depth_ != 0) glDeleteRenderbuffers(1, &depth_);
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  *this = {};
}

void MountingBlit::draw(DisplaySize scanout) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, scanout.width_px, scanout.height_px);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glUseProgram(program_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

}  // namespace kiosk::hal::kms
