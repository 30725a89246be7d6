#include "arap/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "output_path.h"
#include "mesh_builder.h"
#include "mesh_writers.h"
#include "obj_material_files.h"
#include "obj_reader.h"
#include "off_reader.h"
#include "openmesh_reader.h"
#include "ply_reader.h"
#include "text_file.h"

// OFF, OBJ and PLY are parsed here rather than by OpenMesh 9.0, whose read_mesh returns true for almost any broken
// OFF (it duplicates vertices at non-manifold edges, invents faces, reads faces as vertices), stores float points,
// loops for ever on some broken PLY headers, and keeps neither the file's polygons in order nor its statements nor
// a PLY's property types. STL, which has nothing more to keep, goes through OpenMesh.

namespace arap {
namespace {

/// A file that could not be read back is worse than no file: check the document before writing anything.
void checkWritable(const std::filesystem::path& path, const MeshDocument& document) {
  for (Eigen::Index v = 0; v < document.positions.rows(); ++v) {
    if (!document.positions.row(v).allFinite()) {
      refuseToWrite(path, "vertex " + std::to_string(v) + " has a coordinate that is not a finite number");
    }
  }
  const int vertexCount = document.vertexCount();
  for (std::size_t c = 0; c < document.cornerVertices.size(); ++c) {
    const int v = document.cornerVertices[c];
    if (v < 0 || v >= vertexCount) {
      const auto face = std::upper_bound(document.faceStarts.begin(), document.faceStarts.end(), static_cast<int>(c)) -
                        document.faceStarts.begin() - 1;
      refuseToWrite(path, "face " + std::to_string(face) + " refers to vertex " + std::to_string(v) +
                              ", but there are " + std::to_string(vertexCount) + " vertices");
    }
  }
}

/// Thousands separated by commas, as the warnings print counts: 3,225.
std::string grouped(long long count) {
  std::string digits = std::to_string(count);
  for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3) digits.insert(static_cast<std::size_t>(at), ",");
  return digits;
}

std::string countedItems(long long count, const std::string& singular, const std::string& plural) {
  return grouped(count) + " " + (count == 1 ? singular : plural);
}

/// What `document` holds that a file of `format` cannot, as one sentence, or "" when nothing is lost (always so
/// when it goes back to the format it was read from, whose writer keeps the whole file).
std::string droppedContent(const std::filesystem::path& path, const MeshDocument& document, MeshFormat format) {
  if (document.layout && document.format == format) return "";
  std::vector<std::string> dropped;
  const bool obj = format == MeshFormat::Obj, stl = format == MeshFormat::Stl;
  const auto drop = [&](bool lost, long long count, const char* singular, const char* plural) {
    if (lost && count > 0) dropped.push_back(countedItems(count, singular, plural));
  };
  int polygons = 0;
  for (int f = 0; f < document.faceCount(); ++f) polygons += document.faceSize(f) > 3 ? 1 : 0;
  drop(stl, polygons, "polygon (split into triangles)", "polygons (split into triangles)");
  drop(stl, document.vertexNormals.rows(), "vertex normal", "vertex normals");
  drop(stl, document.vertexColors.rows(), "vertex colour", "vertex colours");
  drop(stl, document.vertexTexCoords.rows(), "vertex texture coordinate", "vertex texture coordinates");
  drop(!obj && format != MeshFormat::Ply && !document.cornerTexCoords.empty(), document.texCoords.rows(),
       "texture coordinate", "texture coordinates");
  drop(!obj && !document.cornerNormals.empty(), document.normals.rows(), "normal", "normals");
  drop(!obj, static_cast<long long>(document.materials.size()), "material", "materials");
  drop(!obj, static_cast<long long>(document.groups.size()), "group name", "group names");
  drop(obj || stl, document.faceColors.rows(), "face colour", "face colours");
  if (dropped.empty()) return "";
  std::string list;
  for (std::size_t k = 0; k < dropped.size(); ++k) {
    list += (k == 0 ? "" : k + 1 == dropped.size() ? " and " : ", ") + dropped[k];
  }
  return path.string() + ": the " + extensionOf(format) + " output drops " + list + " that the " +
         extensionOf(document.format) + " input holds, which the format cannot store.";
}

/// The bytes of the texture `source` for its copy `target`; throws OutputError naming both when it cannot be read.
std::string textureBytes(const std::filesystem::path& source, const std::filesystem::path& target) {
  std::ifstream stream(source, std::ios::binary);
  if (!stream) refuseToWrite(target, "the texture " + source.string() + " could not be opened");
  std::string bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (stream.bad()) refuseToWrite(target, "the texture " + source.string() + " could not be read");
  return bytes;
}

/// Writes each file atomically, in order. When one fails, the files this call created before it are removed (a file
/// it replaced keeps its new, whole content), and the failure, which names its file, propagates.
void writeFilesAtomically(const std::vector<CompanionFile>& files) {
  std::vector<std::filesystem::path> created;
  try {
    for (const CompanionFile& file : files) {
      std::error_code error;
      const bool existed = std::filesystem::exists(file.target, error);
      const std::string copied = file.copyOf.empty() ? std::string() : textureBytes(file.copyOf, file.target);
      const std::string& bytes = file.copyOf.empty() ? file.text : copied;
      writeFileAtomically(file.target, [&](std::ostream& stream) {
        stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      });
      if (!existed) created.push_back(file.target);
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& path : created) std::filesystem::remove(path, ignored);
    throw;
  }
}

/// The format written for the path's extension; refuses, before anything is computed, a path no writer can take.
MeshFormat outputFormatFor(const std::filesystem::path& path) {
  const std::string extension = lowercaseExtension(path);
  if (extension == ".off") return MeshFormat::Off;
  if (extension == ".obj") return MeshFormat::Obj;
  if (extension == ".ply") return MeshFormat::Ply;
  if (extension == ".stl") return MeshFormat::Stl;
  refuseToWrite(path, "the extension '" + path.extension().string() +
                          "' is not a format this tool writes; use .off, .obj, .ply or .stl");
}

}  // namespace

LoadedMesh readMesh(const std::filesystem::path& path) {
  checkedFileSize(path);  // A missing file or a directory is named as such, whatever its extension.
  const std::string extension = lowercaseExtension(path);
  if (extension == ".off") return buildMesh(parseOff(path));
  if (extension == ".obj") return buildMesh(parseObj(path));
  if (extension == ".ply") return buildMesh(parsePly(path));
  if (extension == ".stl") return buildMesh(readWithOpenMesh(path));
  throw InputError(path.string() + ": the extension '" + path.extension().string() +
                   "' is not a mesh format this tool reads; use .off, .obj, .ply or .stl.");
}

void checkMeshOutputPath(const std::filesystem::path& path) {
  outputFormatFor(path);
  checkOutputFolder(path);
}

std::vector<std::string> writeMesh(const std::filesystem::path& path, const MeshDocument& document) {
  const MeshFormat format = outputFormatFor(path);
  checkWritable(path, document);
  TexturePlacement textures(path);
  std::vector<CompanionFile> companions;
  std::string text;
  try {
    if (format == MeshFormat::Obj) {
      ObjMaterialFiles materials = objMaterialFiles(document, path, textures);
      text = objText(document, materials.libraryNames);
      if (materials.library) companions.push_back(std::move(*materials.library));
    } else {
      text = format == MeshFormat::Off ? offText(document)
             : format == MeshFormat::Ply ? plyText(document, textures)
                                         : stlText(document);
    }
  } catch (const OutputError& problem) {
    refuseToWrite(path, problem.what());
  }
  // The textures first, then the material library, then the mesh: when the mesh appears, all it names is there.
  companions.insert(companions.begin(), textures.copies().begin(), textures.copies().end());
  companions.push_back({path, std::move(text), {}});
  writeFilesAtomically(companions);
  std::vector<std::string> warnings = textures.warnings();
  if (std::string dropped = droppedContent(path, document, format); !dropped.empty()) {
    warnings.push_back(std::move(dropped));
  }
  return warnings;
}

void writeMesh(const std::filesystem::path& path, const Positions& positions, const Triangles& triangles) {
  writeMesh(path, fromTriangles(positions, triangles));
}

}  // namespace arap
