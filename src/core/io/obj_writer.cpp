#include "file_layout.h"
#include "mesh_writers.h"

namespace arap {
namespace {

void appendLibraries(std::string& out, const std::vector<std::string>& libraryNames) {
  out += "mtllib";
  for (const std::string& name : libraryNames) {
    out += ' ';
    out += name;
  }
  out += '\n';
}

void appendVertex(std::string& out, const MeshDocument& document, int v) {
  out += 'v';
  appendRow(out, document.positions.row(v), true);
}

// The statements of the file it was read from, in their order.
std::string sameFileText(const MeshDocument& document, const FileLayout& layout,
                         const std::vector<std::string>& libraryNames) {
  std::string out;
  out.reserve(layout.text.size() + layout.text.size() / 4);
  bool librariesNamed = false;
  for (const ObjStatement& statement : std::get<ObjLayout>(layout.details).statements) {
    switch (statement.kind) {
      case ObjStatement::Kind::Vertex:
        appendVertex(out, document, statement.index);
        if (statement.text.size > 0) {
          out += ' ';
          out += layout.view(statement.text);
        }
        out += '\n';
        break;
      case ObjStatement::Kind::Normal:
        out += "vn";
        appendRow(out, document.normals.row(statement.index), true);
        out += '\n';
        break;
      case ObjStatement::Kind::MaterialLibrary:
        // The output's libraries are named once, where the input named its first.
        if (!librariesNamed && !libraryNames.empty()) appendLibraries(out, libraryNames);
        librariesNamed = true;
        break;
      case ObjStatement::Kind::Verbatim:
        out += layout.view(statement.text);
        out += '\n';
        break;
    }
  }
  return out;
}

// A document from another format: its vertices (with their colours), texture coordinates and normals, per corner
// when it has them, else per vertex, then the faces with their materials.
std::string convertedText(const MeshDocument& document, const std::vector<std::string>& libraryNames) {
  std::string out = "# Written by arap: " + std::to_string(document.vertexCount()) + " vertices, " +
                    std::to_string(document.faceCount()) + " faces.\n";
  if (!libraryNames.empty()) appendLibraries(out, libraryNames);
  const bool colours = document.vertexColors.rows() == document.vertexCount();
  for (int v = 0; v < document.vertexCount(); ++v) {
    appendVertex(out, document, v);
    if (colours) appendRow(out, document.vertexColors.row(v).head<3>(), true);
    out += '\n';
  }
  const auto appendRows = [&](const char* keyword, const auto& rows) {
    for (Eigen::Index k = 0; k < rows.rows(); ++k) {
      out += keyword;
      appendRow(out, rows.row(k), true);
      out += '\n';
    }
  };
  const bool cornerTex = !document.cornerTexCoords.empty();
  const bool vertexTex = !cornerTex && document.vertexTexCoords.rows() == document.vertexCount();
  if (cornerTex || vertexTex) appendRows("vt", cornerTex ? document.texCoords : document.vertexTexCoords);
  const bool cornerNormal = !document.cornerNormals.empty();
  const bool vertexNormal = !cornerNormal && document.vertexNormals.rows() == document.vertexCount();
  if (cornerNormal || vertexNormal) appendRows("vn", cornerNormal ? document.normals : document.vertexNormals);
  int material = -1;
  for (int f = 0; f < document.faceCount(); ++f) {
    const int faceMaterial = document.faceMaterials.empty() ? -1 : document.faceMaterials[f];
    if (faceMaterial != material && faceMaterial >= 0) {
      out += "usemtl " + document.materials[faceMaterial].name + "\n";
    }
    material = faceMaterial;
    out += 'f';
    for (int c = document.faceStarts[f]; c < document.faceStarts[f + 1]; ++c) {
      const int v = document.cornerVertices[c];
      const int t = cornerTex ? document.cornerTexCoords[c] : vertexTex ? v : -1;
      const int n = cornerNormal ? document.cornerNormals[c] : vertexNormal ? v : -1;
      out += ' ';
      appendInt(out, v + 1);
      if (t >= 0 || n >= 0) out += '/';
      if (t >= 0) appendInt(out, t + 1);
      if (n >= 0) {
        out += '/';
        appendInt(out, n + 1);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace

std::string objText(const MeshDocument& document, const std::vector<std::string>& libraryNames) {
  if (document.layout && std::holds_alternative<ObjLayout>(document.layout->details)) {
    return sameFileText(document, *document.layout, libraryNames);
  }
  return convertedText(document, libraryNames);
}

}  // namespace arap
