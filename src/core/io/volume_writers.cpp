#include <cctype>

#include "mesh_writers.h"
#include "text_file.h"
#include "volume_layout.h"

namespace arap {
namespace {

/// The layout's text with each vertex's "x y z" replaced by the document's, everything else byte for byte.
std::string replacedCoordinates(const VolumeLayout& layout, const Positions& positions) {
  std::string out;
  out.reserve(layout.text.size() + layout.text.size() / 4);
  std::size_t at = 0;
  for (std::size_t v = 0; v < layout.coordinates.size(); ++v) {
    const TextSpan& span = layout.coordinates[v];
    out.append(layout.text, at, span.begin - at);
    appendRow(out, positions.row(static_cast<Eigen::Index>(v)), false);
    at = span.begin + span.size;
  }
  out.append(layout.text, at, std::string::npos);
  return out;
}

/// Corner k of tetrahedron t as the file stores it: the document's, with corners 2 and 3 swapped back when `flip`.
int cornerOf(const Tetrahedra& tetrahedra, Eigen::Index t, int k, bool flip) {
  if (flip && k >= 2) k = 5 - k;
  return tetrahedra(t, k);
}

int labelOf(const std::vector<int>& labels, Eigen::Index at) {
  return labels.empty() ? 0 : labels[static_cast<std::size_t>(at)];
}

std::string meditText(const VolumeDocument& document, bool flip) {
  std::string out = "MeshVersionFormatted 2\nDimension 3\nVertices\n" + std::to_string(document.vertexCount()) + "\n";
  for (Eigen::Index v = 0; v < document.positions.rows(); ++v) {
    appendRow(out, document.positions.row(v), false);
    out += ' ';
    appendInt(out, labelOf(document.vertexLabels, v));
    out += '\n';
  }
  out += "Tetrahedra\n" + std::to_string(document.tetrahedronCount()) + "\n";
  for (Eigen::Index t = 0; t < document.tetrahedra.rows(); ++t) {
    for (int k = 0; k < 4; ++k) {
      appendInt(out, cornerOf(document.tetrahedra, t, k, flip) + 1);
      out += ' ';
    }
    appendInt(out, labelOf(document.tetrahedronLabels, t));
    out += '\n';
  }
  return out + "End\n";
}

/// MSH 2.2, which every reader of gmsh files takes: each tetrahedron with its label as physical group and
/// elementary entity, or with no tags when the document has no labels.
std::string gmshText(const VolumeDocument& document, bool flip) {
  std::string out = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + std::to_string(document.vertexCount()) + "\n";
  for (Eigen::Index v = 0; v < document.positions.rows(); ++v) {
    appendInt(out, v + 1);
    appendRow(out, document.positions.row(v), true);
    out += '\n';
  }
  out += "$EndNodes\n$Elements\n" + std::to_string(document.tetrahedronCount()) + "\n";
  const bool labels = !document.tetrahedronLabels.empty();
  for (Eigen::Index t = 0; t < document.tetrahedra.rows(); ++t) {
    appendInt(out, t + 1);
    if (labels) {
      const int label = labelOf(document.tetrahedronLabels, t);
      out += " 4 2 " + std::to_string(label) + " " + std::to_string(label);
    } else {
      out += " 4 0";
    }
    for (int k = 0; k < 4; ++k) {
      out += ' ';
      appendInt(out, cornerOf(document.tetrahedra, t, k, flip) + 1);
    }
    out += '\n';
  }
  return out + "$EndElements\n";
}

/// Numbered from 1, as TetGen numbers its output; vertex labels as boundary markers, tetrahedron labels as the
/// region attribute.
std::string tetgenNodeText(const VolumeDocument& document) {
  const bool markers = !document.vertexLabels.empty();
  std::string out = std::to_string(document.vertexCount()) + " 3 0 " + (markers ? "1" : "0") + "\n";
  for (Eigen::Index v = 0; v < document.positions.rows(); ++v) {
    appendInt(out, v + 1);
    appendRow(out, document.positions.row(v), true);
    if (markers) {
      out += ' ';
      appendInt(out, labelOf(document.vertexLabels, v));
    }
    out += '\n';
  }
  return out;
}

std::string tetgenEleText(const VolumeDocument& document, bool flip) {
  const bool regions = !document.tetrahedronLabels.empty();
  std::string out = std::to_string(document.tetrahedronCount()) + " 4 " + (regions ? "1" : "0") + "\n";
  for (Eigen::Index t = 0; t < document.tetrahedra.rows(); ++t) {
    appendInt(out, t + 1);
    for (int k = 0; k < 4; ++k) {
      out += ' ';
      appendInt(out, cornerOf(document.tetrahedra, t, k, flip) + 1);
    }
    if (regions) {
      out += ' ';
      appendInt(out, labelOf(document.tetrahedronLabels, t));
    }
    out += '\n';
  }
  return out;
}

/// The TetGen file beside `path` with the extension `lower` (in upper case when `path`'s is).
std::filesystem::path companion(const std::filesystem::path& path, const std::string& lower) {
  const std::string extension = path.extension().string();
  std::string wanted = lower;
  if (extension == ".NODE" || extension == ".ELE") {
    for (char& c : wanted) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return std::filesystem::path(path).replace_extension(wanted);
}

}  // namespace

std::vector<VolumeFile> volumeFiles(const std::filesystem::path& path, VolumeFormat format,
                                    const VolumeDocument& document, std::vector<std::string>& dropped) {
  const VolumeLayout* layout = document.layout.get();
  const bool sameFormat = layout && layout->format == format;
  const bool sameFile = sameFormat && layout->coordinates.size() == static_cast<std::size_t>(document.vertexCount()) &&
                        layout->tetrahedra.rows() == document.tetrahedra.rows() &&
                        layout->tetrahedra == document.tetrahedra;
  if (sameFile) {
    if (format != VolumeFormat::TetGen) return {{path, replacedCoordinates(*layout, document.positions)}};
    std::vector<VolumeFile> files{{companion(path, ".node"), replacedCoordinates(*layout, document.positions)},
                                  {companion(path, ".ele"), layout->eleText}};
    if (layout->hasFace) files.push_back({companion(path, ".face"), layout->faceText});
    return files;
  }
  if (layout) dropped = layout->extras;
  const auto labels = static_cast<std::int64_t>(document.vertexLabels.size());
  if (format == VolumeFormat::Gmsh && labels > 0) dropped.push_back(counted(labels, "vertex label", "vertex labels"));
  const bool flip = sameFormat && layout->flipped;
  switch (format) {
    case VolumeFormat::Medit:
      return {{path, meditText(document, flip)}};
    case VolumeFormat::Gmsh:
      return {{path, gmshText(document, flip)}};
    case VolumeFormat::TetGen:
      break;
  }
  return {{companion(path, ".node"), tetgenNodeText(document)},
          {companion(path, ".ele"), tetgenEleText(document, flip)}};
}

}  // namespace arap
