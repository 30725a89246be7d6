#version 330 core
// Smooth-shaded surface: positions and normals in mesh coordinates, lit in eye space; the texture coordinate,
// colour and region flag of each drawn vertex pass through.
// Attribute locations: as src/viewer/render/vertex_attributes.h names them (the viewer refuses others).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texCoord;
layout(location = 3) in vec4 a_color;
layout(location = 4) in float a_inRegion;  // 1 inside the region of interest (or with none), 0 outside.

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;

out vec3 v_eyePosition;
out vec3 v_eyeNormal;
out vec2 v_texCoord;
out vec4 v_color;
out float v_inRegion;

void main() {
  vec4 eyePosition = u_modelView * vec4(a_position, 1.0);
  v_eyePosition = eyePosition.xyz;
  v_eyeNormal = u_normalMatrix * a_normal;
  v_texCoord = a_texCoord;
  v_color = a_color;
  v_inRegion = a_inRegion;
  gl_Position = u_projection * eyePosition;
}
