// Shader compilation with the driver's log in the error, so a broken shader names its file and line.

#include "gl_program.h"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "shader_library.h"
#include "vertex_attributes.h"

namespace arap::viewer {

namespace {
GlShader compile(GLenum stage, const std::string& file) {
  const std::string source = shaderSource(file);
  GlShader shader = GlShader::create(stage);
  const char* text = source.c_str();
  glShaderSource(shader.id(), 1, &text, nullptr);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
    throw std::runtime_error("The shader " + file + " (" + shaderOrigin() + ") failed to compile: " + log);
  }
  return shader;
}

// The renderer feeds each attribute at its location in vertex_attributes.h; a shader that reads one elsewhere
// would draw from the wrong buffer, so it is refused (an attribute the program does not use has no location).
void checkAttributeLocations(GLuint program, const std::string& vertexFile) {
  for (const VertexAttribute& attribute : kVertexAttributes) {
    const GLint location = glGetAttribLocation(program, attribute.name);
    if (location < 0 || static_cast<unsigned>(location) == attribute.location) continue;
    const std::string expected = std::to_string(attribute.location);
    throw std::runtime_error("The shader " + vertexFile + " (" + shaderOrigin() + ") reads " + attribute.name +
                             " at location " + std::to_string(location) + ", but the viewer feeds it at location " +
                             expected + ": declare it with layout(location = " + expected + ").");
  }
}
}  // namespace

GlProgram::GlProgram(const std::string& vertexFile, const std::string& fragmentFile) {
  const GlShader vertex = compile(GL_VERTEX_SHADER, vertexFile);
  const GlShader fragment = compile(GL_FRAGMENT_SHADER, fragmentFile);
  GlProgramObject program = GlProgramObject::create();
  glAttachShader(program.id(), vertex.id());
  glAttachShader(program.id(), fragment.id());
  glLinkProgram(program.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program.id(), length, nullptr, log.data());
    throw std::runtime_error("The shaders " + vertexFile + " and " + fragmentFile + " failed to link: " + log);
  }
  checkAttributeLocations(program.id(), vertexFile);
  program_ = std::move(program);
}

void GlProgram::use() const { glUseProgram(program_.id()); }

GLint GlProgram::location(const char* name) {
  const auto found = locations_.find(name);
  if (found != locations_.end()) return found->second;
  const GLint where = glGetUniformLocation(program_.id(), name);
  locations_.emplace(name, where);
  return where;
}

void GlProgram::set(const char* name, int value) { glUniform1i(location(name), value); }

void GlProgram::set(const char* name, float value) { glUniform1f(location(name), value); }
void GlProgram::set(const char* name, const glm::vec3& value) {
  glUniform3fv(location(name), 1, glm::value_ptr(value));
}
void GlProgram::set(const char* name, const glm::vec4& value) {
  glUniform4fv(location(name), 1, glm::value_ptr(value));
}
void GlProgram::set(const char* name, const glm::mat3& value) {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void GlProgram::set(const char* name, const glm::mat4& value) {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}

}  // namespace arap::viewer
