#pragma once
/// A linked GLSL program made from one vertex and one fragment shader file, with uniform setters. Needs a current
/// OpenGL 3.3 context.

#include <epoxy/gl.h>

#include <glm/glm.hpp>
#include <string>
#include <unordered_map>

#include "gl_objects.h"

namespace arap::viewer {

/// An OpenGL program object; moves, never copies.
class GlProgram {
 public:
  GlProgram() = default;
  /// Compiles `vertexFile` and `fragmentFile` (names in shaders/, see shaderSource()) and links them. Throws
  /// std::runtime_error with the file name and the driver's log when compiling or linking fails, and naming the
  /// attribute when the program reads one of vertex_attributes.h at another location than the renderer feeds it.
  GlProgram(const std::string& vertexFile, const std::string& fragmentFile);

  /// Binds the program.
  void use() const;

  /// Sets a uniform of the bound program; a name the program does not use is ignored.
  void set(const char* name, int value);
  void set(const char* name, float value);
  void set(const char* name, const glm::vec3& value);
  void set(const char* name, const glm::vec4& value);
  void set(const char* name, const glm::mat3& value);
  void set(const char* name, const glm::mat4& value);

 private:
  GLint location(const char* name);
  GlProgramObject program_;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace arap::viewer
