#include "arap/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <ostream>
#include <string>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "mesh_builder.h"
#include "obj_reader.h"
#include "off_reader.h"
#include "openmesh_reader.h"
#include "text_file.h"

// OFF and OBJ are parsed here rather than by OpenMesh 9.0, whose read_mesh returns true for almost any broken OFF
// (it duplicates vertices at non-manifold edges, invents faces, reads faces as vertices) and stores float points.

namespace arap {
namespace {

std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// Appends the shortest decimal text that reads back as exactly `value` (std::to_chars round-trip guarantee).
void appendDouble(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void appendInt(std::string& out, int value) {
  char buffer[16];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void appendPoints(std::string& out, const Positions& positions, const char* prefix) {
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    out += prefix;
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      appendDouble(out, positions(v, k));
    }
    out += '\n';
  }
}

void appendTriangles(std::string& out, const Triangles& triangles, const char* prefix, int base) {
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    out += prefix;
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      appendInt(out, triangles(f, k) + base);
    }
    out += '\n';
  }
}

std::string offText(const Positions& positions, const Triangles& triangles) {
  std::string out = "OFF\n" + std::to_string(positions.rows()) + " " + std::to_string(triangles.rows()) + " 0\n";
  appendPoints(out, positions, "");
  appendTriangles(out, triangles, "3 ", 0);
  return out;
}

std::string objText(const Positions& positions, const Triangles& triangles) {
  std::string out = "# Written by arap: " + std::to_string(positions.rows()) + " vertices, " +
                    std::to_string(triangles.rows()) + " triangles.\n";
  appendPoints(out, positions, "v ");
  appendTriangles(out, triangles, "f ", 1);
  return out;
}

std::string plyText(const Positions& positions, const Triangles& triangles) {
  std::string out = "ply\nformat ascii 1.0\ncomment Written by arap\nelement vertex " +
                    std::to_string(positions.rows()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                    std::to_string(triangles.rows()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  appendPoints(out, positions, "");
  appendTriangles(out, triangles, "3 ", 0);
  return out;
}

[[noreturn]] void refuseToWrite(const std::filesystem::path& path, const std::string& why) {
  throw OutputError("Could not write " + path.string() + ": " + why + "; no file was changed.");
}

/// A file that could not be read back is worse than no file: check the matrices before writing anything.
void checkWritable(const std::filesystem::path& path, const Positions& positions, const Triangles& triangles) {
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    if (!positions.row(v).allFinite()) {
      refuseToWrite(path, "vertex " + std::to_string(v) + " has a coordinate that is not a finite number");
    }
  }
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (triangles(f, k) < 0 || triangles(f, k) >= positions.rows()) {
        refuseToWrite(path, "triangle " + std::to_string(f) + " refers to vertex " + std::to_string(triangles(f, k)) +
                                ", but there are " + std::to_string(positions.rows()) + " vertices");
      }
    }
  }
}

using MeshFormatter = std::string (*)(const Positions&, const Triangles&);

// The writer for the path's extension; refuses, before anything is computed, a path no writer can take.
MeshFormatter formatterFor(const std::filesystem::path& path) {
  const std::string extension = lowercaseExtension(path);
  if (extension == ".off") return offText;
  if (extension == ".obj") return objText;
  if (extension == ".ply") return plyText;
  refuseToWrite(path, "the extension '" + path.extension().string() +
                          "' is not a format this tool writes; use .off, .obj or .ply");
}

}  // namespace

LoadedMesh readMesh(const std::filesystem::path& path) {
  checkedFileSize(path);  // A missing file or a directory is named as such, whatever its extension.
  const std::string extension = lowercaseExtension(path);
  if (extension == ".off") return buildMesh(parseOff(path));
  if (extension == ".obj") return buildMesh(parseObj(path));
  if (extension == ".ply" || extension == ".stl") return buildMesh(readWithOpenMesh(path));
  throw InputError(path.string() + ": the extension '" + path.extension().string() +
                   "' is not a mesh format this tool reads; use .off, .obj, .ply or .stl.");
}

void checkMeshOutputPath(const std::filesystem::path& path) {
  formatterFor(path);
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) refuseToWrite(path, "it is a directory");
  const auto folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!std::filesystem::is_directory(folder, error)) {
    refuseToWrite(path, "the folder " + folder.string() + " does not exist");
  }
}

void writeMesh(const std::filesystem::path& path, const Positions& positions, const Triangles& triangles) {
  const MeshFormatter format = formatterFor(path);
  checkWritable(path, positions, triangles);
  const std::string text = format(positions, triangles);
  writeFileAtomically(path, [&](std::ostream& stream) {
    stream.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

}  // namespace arap
