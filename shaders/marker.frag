#version 330 core
// A filled disc with a dark rim.
uniform vec3 u_color;

out vec4 fragColor;

void main() {
  vec2 offset = 2.0 * gl_PointCoord - 1.0;
  float r = dot(offset, offset);
  if (r > 1.0) discard;
  vec3 color = r > 0.6 ? 0.35 * u_color : u_color;
  fragColor = vec4(color, 1.0);
}
