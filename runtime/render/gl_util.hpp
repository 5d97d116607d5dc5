// Small GLES 3.0 helpers shared by the render module: shader compile/link with the info log in
// the error, and a GL error check that names the step. GLES3/gl3.h only; no window system.
#pragma once

#include <GLES3/gl3.h>

#include <string>

#include "core/result.hpp"

namespace kiosk::render {

// Compiles and links a vertex + fragment shader; `name` appears in errors ("character: ...").
Result<GLuint> build_program(const char* name, const char* vertex_source, const char* fragment_source);

// Returns an error naming `what` if glGetError reports one (and drains the error queue).
Status check_gl(const char* what);

// Owns one GL object name and deletes it with the matching glDelete* call.
class GlBuffer {
 public:
  GlBuffer() = default;
  ~GlBuffer() {
    if (id_) glDeleteBuffers(1, &id_);
  }
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;
  GLuint create() {
    glGenBuffers(1, &id_);
    return id_;
  }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

class GlVertexArray {
 public:
  GlVertexArray() = default;
  ~GlVertexArray() {
    if (id_) glDeleteVertexArrays(1, &id_);
  }
  GlVertexArray(const GlVertexArray&) = delete;
  GlVertexArray& operator=(const GlVertexArray&) = delete;
  GLuint create() {
    glGenVertexArrays(1, &id_);
    return id_;
  }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

class GlTexture {
 public:
  GlTexture() = default;
  ~GlTexture() {
    if (id_) glDeleteTextures(1, &id_);
  }
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;
  GLuint create() {
    glGenTextures(1, &id_);
    return id_;
  }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

class GlProgram {
 public:
  GlProgram() = default;
  ~GlProgram() {
    if (id_) glDeleteProgram(id_);
  }
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  void reset(GLuint id) {
    if (id_) glDeleteProgram(id_);
    id_ = id;
  }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace kiosk::render
