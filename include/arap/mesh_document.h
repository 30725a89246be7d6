#pragma once
/// A mesh as its file holds it: positions, polygon faces and their attributes, groups and materials, and what the
/// reader kept of the file's own layout, so that writing it back to the same format gives the same file with only
/// the vertices moved. The solver works on its triangle view (`triangles`); the deformed positions are written back
/// with applyDeformation. Eigen and the standard library only.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arap/mesh.h"

namespace arap {

/// The mesh file formats the project reads and writes.
enum class MeshFormat { Off, Obj, Ply, Stl };

/// The format's usual extension with its dot (".off", ".obj", ".ply", ".stl").
const char* extensionOf(MeshFormat format);

/// A material of an OBJ's material library (or a PLY's `comment TextureFile`), as far as the viewer draws it.
struct Material {
  std::string name;                           ///< As `newmtl` and `usemtl` name it.
  Eigen::Vector3f diffuse{0.8f, 0.8f, 0.8f};  ///< `Kd`, linear RGB in [0, 1].
  std::filesystem::path diffuseTexture;       ///< `map_Kd`, resolved against the library's folder; empty when none.
};

/// What a reader kept of a file beyond the document's data (the statements in their order, verbatim text, format
/// details); internal to the core's readers and writers.
struct FileLayout;

/// A mesh read from a file (readMesh), or built in memory (fromTriangles).
struct MeshDocument {
  MeshFormat format = MeshFormat::Off;  ///< The format it was read from.
  std::filesystem::path source;         ///< The file it was read from; empty when built in memory.

  Positions positions;  ///< #V by 3, in file order.

  /// The polygons in file order: face f has the corners faceStarts[f] .. faceStarts[f + 1] - 1 (#F + 1 entries).
  std::vector<int> faceStarts{0};
  std::vector<int> cornerVertices;  ///< The vertex of each corner (faceStarts.back() entries).

  /// The solver's and the viewer's triangles: each polygon fan-split from its first corner (#T by 3).
  Triangles triangles;
  std::vector<int> triangleFaces;  ///< The polygon each triangle comes from (#T).

  Eigen::MatrixX3d vertexNormals;    ///< #V by 3 stored vertex normals (NOFF, PLY nx ny nz), or empty.
  Eigen::MatrixX4f vertexColors;     ///< #V by 4 RGBA in [0, 1] (COFF, PLY, OBJ `v x y z r g b`), or empty.
  Eigen::MatrixX2d vertexTexCoords;  ///< #V by 2 (STOFF, PLY u v), or empty.
  Eigen::MatrixX4f faceColors;       ///< #F by 4 RGBA in [0, 1] (OFF, PLY), or empty.

  Eigen::MatrixX2d texCoords;        ///< The texture coordinates corners refer to (OBJ `vt`), #VT by 2.
  std::vector<int> cornerTexCoords;  ///< Per corner, a row of texCoords or -1; empty when no corner has one.
  Eigen::MatrixX3d normals;          ///< The normals corners refer to (OBJ `vn`), #VN by 3.
  std::vector<int> cornerNormals;    ///< Per corner, a row of normals or -1; empty when no corner has one.

  std::vector<std::string> materialLibraries;  ///< OBJ `mtllib` names, as written (relative to the file's folder).
  std::vector<Material> materials;             ///< Those libraries' materials that could be read, or a PLY's.
  std::vector<int> faceMaterials;              ///< #F: a material index or -1; empty when no face has one.
  std::vector<std::string> groups;             ///< OBJ `g` and `o` names, each once, in order of appearance.

  /// Internal: set by the reader, used by the writer of the same format.
  std::shared_ptr<const FileLayout> layout;

  int vertexCount() const { return static_cast<int>(positions.rows()); }
  int faceCount() const { return static_cast<int>(faceStarts.size()) - 1; }
  int triangleCount() const { return static_cast<int>(triangles.rows()); }
  /// Corners of face f.
  int faceSize(int f) const { return faceStarts[f + 1] - faceStarts[f]; }
  /// Whether the file stores normals that follow the shape (vertex normals or OBJ corner normals).
  bool storesNormals() const { return vertexNormals.rows() > 0 || !cornerNormals.empty(); }
};

/// The corners (indices into MeshDocument::cornerVertices) of the triangles that split the polygons of
/// `faceStarts`: each polygon fanned from its first corner, in the order of MeshDocument::triangles (#T by 3).
Triangles fanCorners(const std::vector<int>& faceStarts);

/// A document of `positions` (#V by 3) and `triangles` (#F by 3), with no attributes, as if read from an OFF file.
MeshDocument fromTriangles(const Positions& positions, const Triangles& triangles);

/// Moves the document's vertices to `positions` (#V by 3) and turns its stored normals with the shape: a vertex
/// normal by its vertex's `rotations` entry (#V rotations, the solver's fittedRotations), a corner normal (OBJ `vn`)
/// by the rotation of the vertex that uses it (when several vertices share it, the normalized mean of their turned
/// normals). `rotations` may be empty when the document stores no normals. Throws std::invalid_argument on a count
/// mismatch.
void applyDeformation(MeshDocument& document, const Positions& positions,
                      const std::vector<Eigen::Matrix3d>& rotations);

}  // namespace arap
