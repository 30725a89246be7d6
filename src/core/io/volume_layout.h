#pragma once
// What the volume readers keep of a file so that its writer gives it back as it was (the text, and where each
// vertex's coordinates sit in it), the tetrahedra as a reader found them, and the parsers and writers of the three
// formats. Internal to the core's readers and writers (VolumeDocument::layout).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arap/volume_mesh.h"
#include "file_layout.h"

namespace arap {

struct VolumeLayout {
  VolumeFormat format = VolumeFormat::Medit;
  // The file's text (TetGen: the .node file's); written back with each vertex's coordinates replaced.
  std::string text;
  std::vector<TextSpan> coordinates;  // #V: the span from a vertex's x to the end of its z in `text`.
  std::string eleText;                // TetGen: the .ele file, written back as it was.
  bool hasFace = false;               // TetGen: a .face file was read beside the pair,
  std::string faceText;               // and this is its text, written back as it was.
  // The tetrahedra the document was read with (positively oriented): the file is written back from `text` only while
  // the document still has them.
  Tetrahedra tetrahedra;
  // The file's tetrahedra were all negatively oriented: the document has corners 2 and 3 of each swapped, and a new
  // file of this format gets them swapped back.
  bool flipped = false;
  // What else the file holds, for the warning of a conversion ("12 triangles", "the $PhysicalNames section").
  std::vector<std::string> extras;

  // The span of `text` from the start of `first` to the end of `last`, two views into it.
  TextSpan spanOf(std::string_view first, std::string_view last) const {
    return {static_cast<std::size_t>(first.data() - text.data()),
            static_cast<std::size_t>(last.data() + last.size() - first.data())};
  }
};

// Tetrahedra as a reader found them, with where each came from so that messages can point into the file.
struct VolumeSoup {
  VolumeFormat format = VolumeFormat::Medit;
  std::filesystem::path source;
  std::string fileName;                          // The file of the vertices, as messages name it.
  std::string tetrahedronFileName;               // The file of the tetrahedra (TetGen's .ele; else fileName).
  std::string tetrahedronNoun = "tetrahedron";   // "element" for gmsh, whose elements are numbered together.
  std::vector<Eigen::Vector3d> points;           // #V, in file order.
  std::vector<std::int64_t> pointNumbers;        // #V: each vertex's number in the file (an index or a gmsh tag).
  std::vector<std::array<int, 4>> tetrahedra;    // 0-based indices into points, each in range, in file order.
  std::vector<std::int64_t> tetrahedronNumbers;  // As the file numbers each.
  std::vector<int> tetrahedronLines;             // 1-based line of each.
  std::vector<int> vertexLabels;                 // #V or empty.
  std::vector<int> tetrahedronLabels;            // #T or empty.
  std::vector<std::string> warnings;
  std::shared_ptr<VolumeLayout> layout;  // The reader's layout, with text, coordinates and extras filled.
};

// Validates `soup` and builds the document: turns a negatively oriented file's tetrahedra around (and says so in a
// notice), and warns of vertices no tetrahedron uses. Throws InputError naming the file, the line and the problem:
// no tetrahedra, a non-finite point, a corner used twice, a zero volume, mixed orientations, a duplicate tetrahedron,
// a face of more than two tetrahedra, or two tetrahedra on the same side of their face. O(T log T).
LoadedVolume buildVolume(VolumeSoup soup);

// The parsers; each throws InputError naming the file, the 1-based line and the problem.
VolumeSoup parseMedit(const std::filesystem::path& path);
VolumeSoup parseGmsh(const std::filesystem::path& path);
// `path` is the .node or the .ele; the other (and an optional .face) has the same stem.
VolumeSoup parseTetGen(const std::filesystem::path& path);

// The smallest number of bytes a record of `tokens` whitespace-separated values takes ("0" and a separator each):
// what a file's size allows of a header's count, so that a corrupt count cannot allocate gigabytes.
inline std::size_t reservable(std::int64_t count, std::size_t fileSize, std::size_t tokens) {
  const std::size_t most = fileSize / (2 * tokens) + 1;
  return count < 0 ? 0 : static_cast<std::size_t>(std::min<std::uint64_t>(static_cast<std::uint64_t>(count), most));
}

// One file of a volume mesh to write.
struct VolumeFile {
  std::filesystem::path target;
  std::string text;
};

// The files of `document` in `format` at `path` (TetGen: the .node, the .ele and maybe the .face beside it): the
// file's own text with the coordinates replaced when the document's layout is of that format and still fits it, else
// new text. `dropped` receives what the format cannot hold, as phrases ("8 vertex labels").
std::vector<VolumeFile> volumeFiles(const std::filesystem::path& path, VolumeFormat format,
                                    const VolumeDocument& document, std::vector<std::string>& dropped);

}  // namespace arap
