#pragma once
/// The vertex attributes the shaders read, each named once with the location the renderer feeds it at. The vertex
/// shaders in shaders/ declare each with the same `layout(location = N)`; GlProgram refuses a program that reads
/// one at another location.

#include <array>

namespace arap::viewer {

/// A vertex attribute: its name in GLSL, its location, and how many floats one vertex has of it.
struct VertexAttribute {
  const char* name;
  unsigned location;
  int components;
};

/// vec3: the vertex's position in mesh coordinates (every vertex shader).
inline constexpr VertexAttribute kPositionAttribute{"a_position", 0, 3};
/// vec3: the vertex's unit normal in mesh coordinates (surface.vert).
inline constexpr VertexAttribute kNormalAttribute{"a_normal", 1, 3};
/// vec2: the drawn vertex's texture coordinate (surface.vert).
inline constexpr VertexAttribute kTexCoordAttribute{"a_texCoord", 2, 2};
/// vec4: the drawn vertex's RGBA colour in [0, 1] (surface.vert).
inline constexpr VertexAttribute kColorAttribute{"a_color", 3, 4};
/// float: 1 inside the region of interest (or with none), 0 outside (surface.vert).
inline constexpr VertexAttribute kInRegionAttribute{"a_inRegion", 4, 1};

/// Every attribute above.
inline constexpr std::array<VertexAttribute, 5> kVertexAttributes{
    kPositionAttribute, kNormalAttribute, kTexCoordAttribute, kColorAttribute, kInRegionAttribute};

}  // namespace arap::viewer
