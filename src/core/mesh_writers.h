#pragma once
// The text of a document in each format the project writes, and the numbers in it. Internal to the core
// (mesh_io.cpp chooses the writer and writes the file atomically).

#include <charconv>
#include <filesystem>
#include <string>

#include "arap/mesh_document.h"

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

// The OBJ text of `document` as it will be written to `output`: the file's own statements when it was read from an
// OBJ (MeshDocument::layout), with `mtllib` paths rewritten to resolve from the output's folder.
std::string objText(const MeshDocument& document, const std::filesystem::path& output);

// The OFF text of `document`: the file's own header and values when it was read from an OFF.
std::string offText(const MeshDocument& document);

// The PLY text of `document`: the file's own bytes with the positions and normals replaced when it was read from a
// PLY (ASCII or binary, every property kept with its type); else ASCII with positions, polygons, and the vertex
// normals, colours and texture coordinates and face colours it holds.
std::string plyText(const MeshDocument& document);

// The STL bytes of `document`'s triangles with their normals recomputed: ASCII with its solid name when it was read
// from an ASCII STL, else binary (with the header and attribute words of the binary STL it was read from).
std::string stlText(const MeshDocument& document);

}  // namespace arap
