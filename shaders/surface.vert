#version 330 core
// Smooth-shaded surface: positions and normals in mesh coordinates, lit in eye space.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;

out vec3 v_eyePosition;
out vec3 v_eyeNormal;

void main() {
  vec4 eyePosition = u_modelView * vec4(a_position, 1.0);
  v_eyePosition = eyePosition.xyz;
  v_eyeNormal = u_normalMatrix * a_normal;
  gl_Position = u_projection * eyePosition;
}
