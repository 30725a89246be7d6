#pragma once
/// What the surface looks like, as the GPU draws it: the mesh's vertices split where a corner's texture coordinate or
/// colour differs from its neighbours' (UV seams, material and face-colour borders), each with its mesh vertex,
/// texture coordinate and colour, and the triangles grouped by material. GL-free, so it is unit-tested without a
/// display.

#include <filesystem>
#include <string>
#include <vector>

#include "arap/mesh_document.h"

namespace arap::viewer {

/// How the surface is coloured: by its material's texture, by the file's colours, or in the plain material colour.
enum class SurfaceShading { Texture, Colors, Plain };

/// The drawn surface of a mesh document.
struct SurfaceAppearance {
  /// Triangles [first, first + count) of `indices` (in triangles, not indices) use material `material` (-1: none).
  struct Range {
    int firstTriangle = 0;
    int triangleCount = 0;
    int material = -1;
  };

  std::vector<int> meshVertex;    ///< Per drawn vertex: the mesh vertex it shows (positions and normals follow it).
  std::vector<float> texCoords;   ///< 2 per drawn vertex: its texture coordinate, (0, 0) where the file has none.
  std::vector<float> colors;      ///< 4 per drawn vertex: the vertex's or face's colour or the material's diffuse,
                                  ///< white where the file has none.
  std::vector<unsigned> indices;  ///< 3 per triangle, into the drawn vertices, ordered by material.
  std::vector<Range> ranges;      ///< The triangles of each material, in order.
  std::vector<std::filesystem::path> textures;  ///< Per material, its diffuse texture (empty when none).
  bool hasTexCoords = false;                    ///< Some corner has a texture coordinate.
  bool hasColors = false;  ///< The file has vertex or face colours, or materials of their own colours.
  /// True when the drawn vertices are the mesh's own, one for one (nothing to split).
  bool sharesMeshVertices() const { return static_cast<int>(meshVertex.size()) == meshVertexCount; }
  int meshVertexCount = 0;

  /// The appearance of `document`. Cost: O(#corners) with a sort of the corners when anything splits.
  static SurfaceAppearance of(const MeshDocument& document);

  /// The shading to start with: the texture when a material has one, the colours when the file has them, else plain.
  SurfaceShading defaultShading() const;
};

}  // namespace arap::viewer
