#version 330 core
uniform vec4 u_color;

out vec4 fragColor;

void main() { fragColor = u_color; }
