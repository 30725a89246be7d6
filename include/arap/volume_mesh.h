#pragma once
/// Tetrahedral (volume) meshes: reading and writing MEDIT `.mesh`, gmsh `.msh` and TetGen `.node`/`.ele` files,
/// and the boundary surface of a set of tetrahedra. Every volume read is validated (finite coordinates, four
/// distinct corners and a nonzero volume per tetrahedron, one orientation, each face shared by at most two
/// tetrahedra from opposite sides, no duplicates) so that the solver can rely on clean tetrahedra. Written back to its
/// own format, a document gives the same file with only the vertex coordinates changed; written to another format,
/// it keeps the vertices, the tetrahedra and what that format can hold of their labels, and says what it drops.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arap/mesh.h"

namespace arap {

/// The volume mesh formats the project reads and writes.
enum class VolumeFormat { Medit, Gmsh, TetGen };

/// The format's usual extension with its dot (".mesh", ".msh", ".node"; a TetGen mesh is a .node and a .ele file).
std::string volumeFormatExtension(VolumeFormat format);

/// What a reader kept of a volume file beyond the document's data (its text, where each vertex's coordinates are,
/// the file's orientation convention); internal to the core's volume readers and writers.
struct VolumeLayout;

/// A tetrahedral mesh read from a file (readVolumeMesh), or built in memory.
struct VolumeDocument {
  VolumeFormat format = VolumeFormat::Medit;  ///< The format it was read from.
  std::filesystem::path source;               ///< The file it was read from; empty when built in memory.

  Positions positions;  ///< #V by 3, in file order.
  /// #T by 4: the file's tetrahedra in file order, 0-based, each positively oriented. When the file's convention is
  /// the other orientation, two corners of every tetrahedron are swapped here and swapped back on writing.
  Tetrahedra tetrahedra;

  /// #V labels of the vertices (MEDIT references, TetGen boundary markers), or empty when the file has none or all
  /// are 0.
  std::vector<int> vertexLabels;
  /// #T labels of the tetrahedra (MEDIT references, gmsh physical groups, TetGen integer region attributes), or
  /// empty when the file has none or all are 0.
  std::vector<int> tetrahedronLabels;

  /// Internal: set by the reader, used by the writer of the same format.
  std::shared_ptr<const VolumeLayout> layout;

  int vertexCount() const { return static_cast<int>(positions.rows()); }
  int tetrahedronCount() const { return static_cast<int>(tetrahedra.rows()); }

  /// A copy of the document with its vertices at `positions` (#V by 3), e.g. deformed ones; everything else,
  /// the file's layout included, is shared. Throws std::invalid_argument when the row count is not #V.
  VolumeDocument withPositions(const Positions& positions) const;
};

/// A volume mesh read from a file, and what the reader noticed about it.
struct LoadedVolume {
  VolumeDocument mesh;                ///< What the file holds.
  std::vector<std::string> warnings;  ///< Accepted oddities (vertices no tetrahedron uses), each a sentence.
  std::vector<std::string> notices;   ///< Informational sentences (e.g. the file's tetrahedra are negatively oriented).
};

/// Whether `path` names a volume mesh by its extension (case-insensitive): .mesh, .msh, .node or .ele.
bool isVolumeMeshPath(const std::filesystem::path& path);

/// Reads a volume mesh by its extension (case-insensitive): MEDIT ASCII .mesh, gmsh ASCII .msh (versions 2.2 and
/// 4.1), or a TetGen .node and .ele pair (either may be named; the other, and an optional .face, have the same stem).
/// Linear tetrahedra only; the file's other sections and elements (boundary triangles, edges, points, data) are kept
/// for writing back. Throws InputError naming the file, the line and the problem.
LoadedVolume readVolumeMesh(const std::filesystem::path& path);

/// Throws OutputError when writeVolumeMesh could not write `path` whatever the mesh: an extension other than .mesh,
/// .msh, .node or .ele, a directory in the way, or a missing folder.
void checkVolumeOutputPath(const std::filesystem::path& path);

/// Writes `document` as .mesh, .msh or TetGen .node + .ele (by extension; `out.node` and `out.ele` both write the
/// pair) with the shortest digits that read back as the same doubles, each file atomically (when one of a TetGen
/// pair fails, the files this call created are removed). To the format it was read from, while the document keeps
/// the tetrahedra it was read with, the file comes back byte for byte with only the vertex coordinates changed
/// (a TetGen .face is written beside it); else a new file holds the vertices, the tetrahedra and their labels as far
/// as the format can (gmsh: version 2.2 with physical groups; TetGen: numbered from 1). Returns the warnings: one
/// sentence saying what the target format cannot hold. Throws OutputError naming the file that failed.
std::vector<std::string> writeVolumeMesh(const std::filesystem::path& path, const VolumeDocument& document);

/// The faces used by exactly one of `tetrahedra` (#T by 4, positively oriented), each counter-clockwise seen from
/// outside, in the order of the tetrahedra and, within one, of the faces opposite corners 0, 1, 2 and 3 (#F by 3).
/// O(T log T).
Triangles boundaryTriangles(const Tetrahedra& tetrahedra);

}  // namespace arap
