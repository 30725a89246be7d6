#pragma once
/// Owning, move-only handles to OpenGL objects: each deletes its object when it goes, so nothing is deleted by hand
/// and nothing leaks when a constructor throws halfway. Making or deleting one needs a current OpenGL 3.3 context.

#include <epoxy/gl.h>

#include <utility>

namespace arap::viewer {

/// One OpenGL object of a kind (`Kind::create` makes one and returns its name, `Kind::destroy` deletes it), or none.
/// Moves, never copies.
template <class Kind>
class GlObject {
 public:
  /// No object (name 0): nothing to delete.
  GlObject() = default;
  /// Makes a new object; `args` go to `Kind::create` (a shader's stage, for one).
  template <class... Args>
  static GlObject create(Args... args) {
    return GlObject(Kind::create(args...));
  }
  ~GlObject() { reset(); }
  GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  /// The object's OpenGL name; 0 when there is none.
  GLuint id() const { return id_; }
  /// Whether there is an object.
  explicit operator bool() const { return id_ != 0; }
  /// Deletes the object, if any, leaving none.
  void reset() {
    if (id_ != 0) Kind::destroy(std::exchange(id_, 0));
  }

 private:
  explicit GlObject(GLuint id) : id_(id) {}
  GLuint id_ = 0;
};

/// How each kind of object is made and deleted.
struct GlBufferKind {
  static GLuint create();
  static void destroy(GLuint id);
};
struct GlVertexArrayKind {
  static GLuint create();
  static void destroy(GLuint id);
};
struct GlTextureKind {
  static GLuint create();
  static void destroy(GLuint id);
};
struct GlShaderKind {
  static GLuint create(GLenum stage);  ///< GL_VERTEX_SHADER or GL_FRAGMENT_SHADER.
  static void destroy(GLuint id);
};
struct GlProgramKind {
  static GLuint create();
  static void destroy(GLuint id);
};

/// A buffer object: vertex data or indices.
using GlBuffer = GlObject<GlBufferKind>;
/// A vertex array object: which buffers feed which attributes, and the bound index buffer.
using GlVertexArray = GlObject<GlVertexArrayKind>;
/// A texture object.
using GlTexture = GlObject<GlTextureKind>;
/// A shader object of one stage (GlShader::create(GL_VERTEX_SHADER)).
using GlShader = GlObject<GlShaderKind>;
/// A bare program object; GlProgram (gl_program.h) compiles, links and sets uniforms on one.
using GlProgramObject = GlObject<GlProgramKind>;

}  // namespace arap::viewer
