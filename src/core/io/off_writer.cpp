#include "file_layout.h"
#include "mesh_writers.h"

namespace arap {
namespace {

void appendFaceIndices(std::string& out, const MeshDocument& document, int f) {
  appendInt(out, document.faceSize(f));
  for (int c = document.faceStarts[f]; c < document.faceStarts[f + 1]; ++c) {
    out += ' ';
    appendInt(out, document.cornerVertices[c]);
  }
}

// The file it was read from: its keyword and counts, each vertex's values after its position (and normal) and
// each face's after its indices as written.
std::string sameFileText(const MeshDocument& document, const FileLayout& layout) {
  const OffLayout& off = std::get<OffLayout>(layout.details);
  std::string out = off.keyword + "\n" + std::to_string(document.vertexCount()) + " " +
                    std::to_string(document.faceCount()) + (off.edgeCount.empty() ? "" : " " + off.edgeCount) + "\n";
  out.reserve(layout.text.size() + layout.text.size() / 4);
  for (int v = 0; v < document.vertexCount(); ++v) {
    appendRow(out, document.positions.row(v), false);
    if (off.normals) appendRow(out, document.vertexNormals.row(v), true);
    if (!off.vertexTails.empty() && off.vertexTails[v].size > 0) {
      out += ' ';
      out += layout.view(off.vertexTails[v]);
    }
    out += '\n';
  }
  for (int f = 0; f < document.faceCount(); ++f) {
    appendFaceIndices(out, document, f);
    if (!off.faceTails.empty() && off.faceTails[f].size > 0) {
      out += ' ';
      out += layout.view(off.faceTails[f]);
    }
    out += '\n';
  }
  return out;
}

// A document from another format: the ST, C and N prefixes for what it holds per vertex (texture coordinates,
// colours, normals) and face colours after the indices.
std::string convertedText(const MeshDocument& document) {
  const int vertexCount = document.vertexCount();
  const bool normals = document.vertexNormals.rows() == vertexCount;
  const bool colours = document.vertexColors.rows() == vertexCount;
  const bool texCoords = document.vertexTexCoords.rows() == vertexCount;
  const bool faceColours = document.faceColors.rows() == document.faceCount();
  std::string out = std::string(texCoords ? "ST" : "") + (colours ? "C" : "") + (normals ? "N" : "") + "OFF\n" +
                    std::to_string(vertexCount) + " " + std::to_string(document.faceCount()) + " 0\n";
  for (int v = 0; v < vertexCount; ++v) {
    appendRow(out, document.positions.row(v), false);
    if (normals) appendRow(out, document.vertexNormals.row(v), true);
    if (colours) appendRow(out, document.vertexColors.row(v), true);
    if (texCoords) appendRow(out, document.vertexTexCoords.row(v), true);
    out += '\n';
  }
  for (int f = 0; f < document.faceCount(); ++f) {
    appendFaceIndices(out, document, f);
    if (faceColours) appendRow(out, document.faceColors.row(f), true);
    out += '\n';
  }
  return out;
}

}  // namespace

std::string offText(const MeshDocument& document) {
  if (document.layout && std::holds_alternative<OffLayout>(document.layout->details)) {
    return sameFileText(document, *document.layout);
  }
  return convertedText(document);
}

}  // namespace arap
