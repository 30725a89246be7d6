#version 330 core
// Lines in mesh coordinates (wireframe, brush circle) or in pixels (selection box), by the matrix given.
// Attribute locations: as src/viewer/render/vertex_attributes.h names them (the viewer refuses others).
layout(location = 0) in vec3 a_position;

uniform mat4 u_transform;
uniform float u_depthBias;

void main() {
  gl_Position = u_transform * vec4(a_position, 1.0);
  gl_Position.z -= u_depthBias * gl_Position.w;
}
