// Making and deleting each kind of OpenGL object, for the owning handles of gl_objects.h.

#include "gl_objects.h"

namespace arap::viewer {

GLuint GlBufferKind::create() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return id;
}
void GlBufferKind::destroy(GLuint id) { glDeleteBuffers(1, &id); }

GLuint GlVertexArrayKind::create() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return id;
}
void GlVertexArrayKind::destroy(GLuint id) { glDeleteVertexArrays(1, &id); }

GLuint GlTextureKind::create() {
  GLuint id = 0;
  glGenTextures(1, &id);
  return id;
}
void GlTextureKind::destroy(GLuint id) { glDeleteTextures(1, &id); }

GLuint GlShaderKind::create(GLenum stage) { return glCreateShader(stage); }
void GlShaderKind::destroy(GLuint id) { glDeleteShader(id); }

GLuint GlProgramKind::create() { return glCreateProgram(); }
void GlProgramKind::destroy(GLuint id) { glDeleteProgram(id); }

}  // namespace arap::viewer
