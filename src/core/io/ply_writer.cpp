#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "arap/errors.h"
#include "file_layout.h"
#include "mesh_writers.h"
#include "text_file.h"

namespace arap {
namespace {

// A value the document changed and where it goes.
struct Replacement {
  PlyField field;
  double value;
};

// The unit normal of face f by Newell's method (exact for planar polygons, a fair average otherwise); zero for a
// face of no area.
Eigen::Vector3d faceNormal(const MeshDocument& document, int f) {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  const int first = document.faceStarts[f], end = document.faceStarts[f + 1];
  for (int c = first; c < end; ++c) {
    const Eigen::Vector3d p = document.positions.row(document.cornerVertices[c]).transpose();
    const Eigen::Vector3d q = document.positions.row(document.cornerVertices[c + 1 < end ? c + 1 : first]).transpose();
    normal += p.cross(q);
  }
  const double length = normal.norm();
  return length > 0 ? Eigen::Vector3d(normal / length) : normal;
}

void appendAsciiValue(std::string& out, double value, PlyType type) {
  if (type == PlyType::Float64) {
    appendDouble(out, value);
  } else if (type == PlyType::Float32) {
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), static_cast<float>(value));
    out.append(buffer, result.ptr);
  } else {
    appendInt(out, std::llround(value));
  }
}

// The header of the file it was read from, each `comment TextureFile` naming its texture as `names` does.
std::string renamedHeader(std::string_view header, const std::vector<std::string>& names) {
  std::string out;
  std::size_t at = 0, texture = 0;
  while (at < header.size()) {
    const std::size_t end = std::min(header.find('\n', at), header.size());
    const std::string_view line = header.substr(at, end - at);
    std::size_t next = at;
    const std::vector<std::string_view> words = nextLineWords(header, next);
    if (words.size() == 3 && words[0] == "comment" && words[1] == "TextureFile" && texture < names.size()) {
      out += "comment TextureFile " + names[texture++];
      if (!line.empty() && line.back() == '\r') out += '\r';
    } else {
      out += line;
    }
    if (end < header.size()) out += '\n';
    at = end + 1;
  }
  return out;
}

// The file it was read from, with the positions, normals and face normals replaced in place, and its textures'
// names as `textures` places them (the header rewritten only when one changes).
std::string sameFileText(const MeshDocument& document, const FileLayout& layout, TexturePlacement& textures) {
  const PlyLayout& ply = std::get<PlyLayout>(layout.details);
  std::vector<Replacement> replacements;
  replacements.reserve(ply.positionFields.size() + ply.normalFields.size() + ply.faceNormalFields.size());
  for (std::size_t k = 0; k < ply.positionFields.size(); ++k) {
    replacements.push_back({ply.positionFields[k], document.positions(static_cast<Eigen::Index>(k / 3), k % 3)});
  }
  for (std::size_t k = 0; k < ply.normalFields.size(); ++k) {
    replacements.push_back({ply.normalFields[k], document.vertexNormals(static_cast<Eigen::Index>(k / 3), k % 3)});
  }
  for (std::size_t f = 0; 3 * f < ply.faceNormalFields.size(); ++f) {
    const Eigen::Vector3d normal = faceNormal(document, static_cast<int>(f));
    for (int k = 0; k < 3; ++k) replacements.push_back({ply.faceNormalFields[3 * f + k], normal[k]});
  }
  for (const Replacement& r : replacements) {
    if (!fitsPlyType(r.value, r.field.type)) {
      throw OutputError("a deformed position or normal, " + std::to_string(r.value) +
                        ", is beyond the range of the file's " + plyTypeName(r.field.type) +
                        " property; write the result as .off or .obj instead");
    }
  }
  std::vector<std::string> textureNames = ply.textureFiles;
  for (std::size_t k = 0; k < textureNames.size() && k < document.materials.size(); ++k) {
    const std::filesystem::path& texture = document.materials[k].diffuseTexture;
    if (!texture.empty()) {
      textureNames[k] = textures.place(texture, document.source.string() + ": comment TextureFile " + textureNames[k]);
    }
  }
  // The body's fields keep their offsets: the header, if renamed, replaces the first bodyStart bytes at the end.
  const auto withTextureNames = [&](std::string out) {
    if (textureNames != ply.textureFiles) {
      const std::string_view header = std::string_view(layout.text).substr(0, ply.bodyStart);
      out.replace(0, ply.bodyStart, renamedHeader(header, textureNames));
    }
    return out;
  };
  if (ply.encoding != PlyEncoding::Ascii) {
    std::string out = layout.text;
    const bool swap = ply.encoding == PlyEncoding::BinaryBigEndian;
    for (const Replacement& r : replacements) encodePlyValue(r.value, r.field.type, swap, out.data() + r.field.offset);
    return withTextureNames(std::move(out));
  }
  const auto byOffset = [](const Replacement& a, const Replacement& b) { return a.field.offset < b.field.offset; };
  if (!std::is_sorted(replacements.begin(), replacements.end(), byOffset)) {
    std::sort(replacements.begin(), replacements.end(), byOffset);
  }
  std::string out;
  out.reserve(layout.text.size() + layout.text.size() / 4);
  std::size_t copied = 0;
  for (const Replacement& r : replacements) {
    out.append(layout.text, copied, r.field.offset - copied);
    appendAsciiValue(out, r.value, r.field.type);
    copied = r.field.offset + r.field.size;
  }
  out.append(layout.text, copied, std::string::npos);
  return withTextureNames(std::move(out));
}

void appendColourBytes(std::string& out, const Eigen::Vector4f& colour) {
  for (int k = 0; k < 4; ++k) {
    out += ' ';
    appendInt(out, std::lround(std::clamp(colour[k], 0.0f, 1.0f) * 255.0f));
  }
}

// The diffuse textures of the document's materials, each once, as `textures` names them, and each material's index
// among them (-1 for none).
struct PlyTextures {
  std::vector<std::string> names;
  std::vector<int> ofMaterial;
};

PlyTextures placedTextures(const MeshDocument& document, TexturePlacement& textures) {
  PlyTextures placed;
  for (const Material& material : document.materials) {
    int index = -1;
    if (!material.diffuseTexture.empty()) {
      const std::string where = (document.source.empty() ? "" : document.source.string() + ": ") + "material " +
                                material.name;
      const std::string name = textures.place(material.diffuseTexture, where);
      const auto known = std::find(placed.names.begin(), placed.names.end(), name);
      index = static_cast<int>(known - placed.names.begin());
      if (known == placed.names.end()) placed.names.push_back(name);
    }
    placed.ofMaterial.push_back(index);
  }
  return placed;
}

}  // namespace

std::string plyText(const MeshDocument& document, TexturePlacement& textures) {
  if (document.layout && std::holds_alternative<PlyLayout>(document.layout->details)) {
    return sameFileText(document, *document.layout, textures);
  }
  const int vertexCount = document.vertexCount();
  const bool normals = document.vertexNormals.rows() == vertexCount;
  const bool colours = document.vertexColors.rows() == vertexCount;
  const bool texCoords = document.vertexTexCoords.rows() == vertexCount;
  const bool faceColours = document.faceColors.rows() == document.faceCount();
  // Corner texture coordinates as MeshLab writes them (floats, u v per corner); a corner without one gets 0 0.
  const bool cornerTexCoords = !texCoords && !document.cornerTexCoords.empty();
  const PlyTextures placed = placedTextures(document, textures);
  const bool textureNumbers = placed.names.size() > 1 && !document.faceMaterials.empty();
  std::string out = "ply\nformat ascii 1.0\ncomment Written by arap\n";
  for (const std::string& name : placed.names) out += "comment TextureFile " + name + "\n";
  out += "element vertex " + std::to_string(vertexCount) +
         "\nproperty double x\nproperty double y\nproperty double z\n";
  if (normals) out += "property double nx\nproperty double ny\nproperty double nz\n";
  if (colours) out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  if (texCoords) out += "property double u\nproperty double v\n";
  int largestFace = 3;
  for (int f = 0; f < document.faceCount(); ++f) largestFace = std::max(largestFace, document.faceSize(f));
  out += "element face " + std::to_string(document.faceCount()) + "\nproperty list " +
         (largestFace > 255 ? "int" : "uchar") + " int vertex_indices\n";
  if (cornerTexCoords) {
    out += std::string("property list ") + (2 * largestFace > 255 ? "int" : "uchar") + " float texcoord\n";
  }
  if (textureNumbers) out += "property int texnumber\n";
  if (faceColours) out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  out += "end_header\n";
  for (int v = 0; v < vertexCount; ++v) {
    appendRow(out, document.positions.row(v), false);
    if (normals) appendRow(out, document.vertexNormals.row(v), true);
    if (colours) appendColourBytes(out, document.vertexColors.row(v).transpose());
    if (texCoords) appendRow(out, document.vertexTexCoords.row(v), true);
    out += '\n';
  }
  for (int f = 0; f < document.faceCount(); ++f) {
    appendInt(out, document.faceSize(f));
    for (int c = document.faceStarts[f]; c < document.faceStarts[f + 1]; ++c) {
      out += ' ';
      appendInt(out, document.cornerVertices[c]);
    }
    if (cornerTexCoords) {
      out += ' ';
      appendInt(out, 2 * document.faceSize(f));
      for (int c = document.faceStarts[f]; c < document.faceStarts[f + 1]; ++c) {
        const int t = document.cornerTexCoords[c];
        for (int k = 0; k < 2; ++k) {
          out += ' ';
          appendAsciiValue(out, t >= 0 ? document.texCoords(t, k) : 0.0, PlyType::Float32);
        }
      }
    }
    if (textureNumbers) {
      const int material = document.faceMaterials[f];
      out += ' ';
      appendInt(out, material >= 0 ? placed.ofMaterial[material] : -1);
    }
    if (faceColours) appendColourBytes(out, document.faceColors.row(f).transpose());
    out += '\n';
  }
  return out;
}

}  // namespace arap
