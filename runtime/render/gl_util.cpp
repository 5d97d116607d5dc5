#include "render/gl_util.hpp"

#include <cstdio>
#include <vector>

namespace kiosk::render {
namespace {

std::string hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", value);
  return text;
}

Result<GLuint> compile(const char* name, GLenum stage, const char* source) {
  GLuint shader = glCreateShader(stage);
  if (shader == 0) return make_error(std::string(name) + ": glCreateShader failed");
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1));
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteShader(shader);
  return make_error(std::string(name) + ": " + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                    " shader does not compile: " + log.data());
}

}  // namespace

Result<GLuint> build_program(const char* name, const char* vertex_source, const char* fragment_source) {
  auto vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  if (!vs) return vs.error();
  auto fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1));
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteProgram(program);
  return make_error(std::string(name) + ": program does not link: " + log.data());
}

Status check_gl(const char* what) {
  GLenum first = glGetError();
  if (first == GL_NO_ERROR) return {};
  while (glGetError() != GL_NO_ERROR) {
  }
  return make_error(std::string(what) + ": GL error " + hex(first));
}

}  // namespace kiosk::render
