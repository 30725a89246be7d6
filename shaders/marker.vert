#version 330 core
// Constrained vertices drawn as round point sprites, pulled slightly towards the eye so the surface does not hide
// them.
// Attribute locations: as src/viewer/render/vertex_attributes.h names them (the viewer refuses others).
layout(location = 0) in vec3 a_position;

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform float u_pointSize;
uniform float u_depthBias;

void main() {
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
  gl_Position.z -= u_depthBias * gl_Position.w;
  gl_PointSize = u_pointSize;
}
