#pragma once
// The text of a document in each format the project writes, and the numbers in it. Internal to the core
// (mesh_io.cpp chooses the writer and writes the file atomically).

#include <charconv>
#include <filesystem>
#include <string>
#include <vector>

#include "arap/mesh_document.h"
#include "texture_placement.h"

namespace arap {

// Appends the shortest decimal text that reads back as exactly `value` (std::to_chars round-trip guarantee).
inline void appendDouble(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

inline void appendInt(std::string& out, long long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

// Appends the row's values separated by single spaces, each preceded by a space when `leadingSpace`.
template <typename Row>
void appendRow(std::string& out, const Row& row, bool leadingSpace) {
  for (Eigen::Index k = 0; k < row.size(); ++k) {
    if (leadingSpace || k > 0) out += ' ';
    appendDouble(out, static_cast<double>(row(k)));
  }
}

// The OBJ text of `document`: the file's own statements when it was read from an OBJ (MeshDocument::layout), with
// one `mtllib` statement naming `libraryNames` (objMaterialFiles) where the input named its first library.
std::string objText(const MeshDocument& document, const std::vector<std::string>& libraryNames);

// The OFF text of `document`: the file's own header and values when it was read from an OFF.
std::string offText(const MeshDocument& document);

// The PLY text of `document`: the file's own bytes with the positions and normals replaced when it was read from a
// PLY (ASCII or binary, every property kept with its type; a `comment TextureFile` line renamed only when `textures`
// places its texture under another name); else ASCII with positions, polygons, and the vertex
// normals, colours and texture coordinates, the corner texture coordinates (MeshLab's face `texcoord` list) and
// face colours it holds, and a `comment TextureFile NAME` line for each of its materials' diffuse textures (placed
// with `textures`; with a face `texnumber` when there are several), which MeshLab and trimesh read.
std::string plyText(const MeshDocument& document, TexturePlacement& textures);

// The STL bytes of `document`'s triangles with their normals recomputed: ASCII with its solid name when it was read
// from an ASCII STL, else binary (with the header and attribute words of the binary STL it was read from).
std::string stlText(const MeshDocument& document);

}  // namespace arap
