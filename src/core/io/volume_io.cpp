#include <algorithm>
#include <cctype>
#include <ostream>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "output_path.h"
#include "text_file.h"
#include "volume_layout.h"

namespace arap {
namespace {

std::optional<VolumeFormat> formatOf(const std::filesystem::path& path) {
  const std::string extension = lowercaseExtension(path);
  if (extension == ".mesh") return VolumeFormat::Medit;
  if (extension == ".msh") return VolumeFormat::Gmsh;
  if (extension == ".node" || extension == ".ele") return VolumeFormat::TetGen;
  return std::nullopt;
}

VolumeFormat outputFormatFor(const std::filesystem::path& path) {
  if (const auto format = formatOf(path)) return *format;
  refuseToWrite(path, "the extension '" + path.extension().string() +
                          "' is not a volume mesh format this tool writes; use .mesh, .msh, .node or .ele");
}

/// A file that could not be read back is worse than no file: check the document before writing anything.
void checkWritable(const std::filesystem::path& path, const VolumeDocument& document) {
  for (Eigen::Index v = 0; v < document.positions.rows(); ++v) {
    if (!document.positions.row(v).allFinite()) {
      refuseToWrite(path, "vertex " + std::to_string(v) + " has a coordinate that is not a finite number");
    }
  }
  for (Eigen::Index t = 0; t < document.tetrahedra.rows(); ++t) {
    for (int k = 0; k < 4; ++k) {
      const int v = document.tetrahedra(t, k);
      if (v < 0 || v >= document.vertexCount()) {
        refuseToWrite(path, "tetrahedron " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                                ", but there are " + std::to_string(document.vertexCount()) + " vertices");
      }
    }
  }
  const auto labelsFit = [](std::size_t labels, int count) { return labels == 0 || labels == std::size_t(count); };
  if (!labelsFit(document.vertexLabels.size(), document.vertexCount()) ||
      !labelsFit(document.tetrahedronLabels.size(), document.tetrahedronCount())) {
    refuseToWrite(path, "the document's labels do not match its vertex and tetrahedron counts");
  }
}

/// Writes each file atomically, in order. When one fails, the files this call created before it are removed (a file
/// it replaced keeps its new, whole content), and the failure, which names its file, propagates.
void writeFilesAtomically(const std::vector<VolumeFile>& files) {
  std::vector<std::filesystem::path> created;
  try {
    for (const VolumeFile& file : files) {
      std::error_code error;
      const bool existed = std::filesystem::exists(file.target, error);
      writeFileAtomically(file.target, [&](std::ostream& stream) {
        stream.write(file.text.data(), static_cast<std::streamsize>(file.text.size()));
      });
      if (!existed) created.push_back(file.target);
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& path : created) std::filesystem::remove(path, ignored);
    throw;
  }
}

}  // namespace

bool isVolumeMeshPath(const std::filesystem::path& path) { return formatOf(path).has_value(); }

LoadedVolume readVolumeMesh(const std::filesystem::path& path) {
  checkedFileSize(path);  // A missing file or a directory is named as such, whatever its extension.
  const auto format = formatOf(path);
  if (!format) {
    throw InputError(path.string() + ": the extension '" + path.extension().string() +
                     "' is not a volume mesh format this tool reads; use .mesh, .msh, .node or .ele.");
  }
  switch (*format) {
    case VolumeFormat::Medit:
      return buildVolume(parseMedit(path));
    case VolumeFormat::Gmsh:
      return buildVolume(parseGmsh(path));
    case VolumeFormat::TetGen:
      break;
  }
  return buildVolume(parseTetGen(path));
}

void checkVolumeOutputPath(const std::filesystem::path& path) {
  outputFormatFor(path);
  checkOutputFolder(path);
}

std::vector<std::string> writeVolumeMesh(const std::filesystem::path& path, const VolumeDocument& document) {
  const VolumeFormat format = outputFormatFor(path);
  checkWritable(path, document);
  std::vector<std::string> dropped;
  const std::vector<VolumeFile> files = volumeFiles(path, format, document, dropped);
  writeFilesAtomically(files);
  if (dropped.empty()) return {};
  std::string list;
  for (std::size_t k = 0; k < dropped.size(); ++k) {
    list += (k == 0 ? "" : k + 1 == dropped.size() ? " and " : ", ") + dropped[k];
  }
  const std::string output = volumeFormatExtension(format), input = volumeFormatExtension(document.format);
  const bool sameFormat = document.layout && document.layout->format == format;
  return {
      path.string() + ": the " + output + " output drops " + list + " that the " + input + " input holds, " +
      (sameFormat ? "since its tetrahedra are no longer those it was read with." : "which the format cannot store.")};
}

}  // namespace arap
