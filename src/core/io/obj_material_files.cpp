#include "obj_material_files.h"

#include <algorithm>
#include <system_error>

#include "file_layout.h"
#include "material_library.h"
#include "mesh_writers.h"
#include "text_file.h"

namespace arap {
namespace {

namespace fs = std::filesystem;

// The name a material library `name` (relative to the input's folder) has from the output's folder: unchanged when
// both are the same folder, else the relative path to it (absolute when there is none).
std::string relocatedLibrary(const std::string& name, const fs::path& source, const fs::path& output) {
  if (source.empty() || fs::path(name).is_absolute()) return name;
  std::error_code error;
  const fs::path from = fs::weakly_canonical(fs::absolute(source, error).parent_path(), error);
  const fs::path to = fs::weakly_canonical(fs::absolute(output, error).parent_path(), error);
  if (error || from == to) return name;
  const fs::path library = (from / name).lexically_normal();
  const fs::path relative = library.lexically_relative(to);
  return (relative.empty() ? library : relative).generic_string();
}

// The library's text with each texture statement's file (its last word) renamed as `textures` places it; every
// other line, comments and line endings included, as it was.
std::string carriedText(const MaterialLibrary& library, TexturePlacement& textures) {
  std::string out;
  out.reserve(library.text.size() + 64);
  std::size_t at = 0;
  int number = 0;
  while (at < library.text.size()) {
    const std::size_t end = std::min(library.text.find('\n', at), library.text.size());
    const std::string_view line = std::string_view(library.text).substr(at, end - at);
    ++number;
    const std::vector<TextLine> statement = tokenizedLines(line);
    const auto& tokens = statement.empty() ? std::vector<std::string_view>() : statement.front().tokens;
    if (tokens.size() >= 2 && isTextureStatement(tokens.front())) {
      const std::string where = library.path.string() + ": line " + std::to_string(number);
      for (std::size_t k = 0; k + 1 < tokens.size(); ++k) {
        out += tokens[k];
        out += ' ';
      }
      out += textures.place(library.path.parent_path() / std::string(tokens.back()), where);
      if (!line.empty() && line.back() == '\r') out += '\r';
    } else {
      out += line;
    }
    if (end < library.text.size()) out += '\n';
    at = end + 1;
  }
  if (!out.empty() && out.back() != '\n') out += '\n';
  return out;
}

// A library of the document's materials as far as it holds them: names, diffuse colours and diffuse textures.
std::string materialsText(const MeshDocument& document, TexturePlacement& textures) {
  std::string out = "# Written by arap\n";
  for (const Material& material : document.materials) {
    out += "newmtl " + material.name + "\nKd";
    appendRow(out, material.diffuse.cast<double>().transpose(), true);
    out += '\n';
    if (!material.diffuseTexture.empty()) {
      out += "map_Kd " + textures.place(material.diffuseTexture, "material " + material.name) + "\n";
    }
  }
  return out;
}

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::exists(a, error) && fs::exists(b, error) && fs::equivalent(a, b, error);
}

}  // namespace

ObjMaterialFiles objMaterialFiles(const MeshDocument& document, const fs::path& output, TexturePlacement& textures) {
  ObjMaterialFiles files;
  const ObjLayout* layout = document.layout ? std::get_if<ObjLayout>(&document.layout->details) : nullptr;
  const std::vector<MaterialLibrary> none;
  const std::vector<MaterialLibrary>& libraries = layout ? layout->libraries : none;
  const bool anyReadable =
      std::any_of(libraries.begin(), libraries.end(), [](const MaterialLibrary& l) { return l.readable; });
  // A document from another format (a PLY's TextureFile) or built in memory: a library of its materials.
  const bool generated = !layout && !document.materials.empty();
  if (!anyReadable && !generated) {
    for (const std::string& name : document.materialLibraries) {
      files.libraryNames.push_back(relocatedLibrary(name, document.source, output));
    }
    return files;
  }
  fs::path target = output;
  target.replace_extension(".mtl");
  const bool inputsOwn = std::any_of(libraries.begin(), libraries.end(),
                                     [&](const MaterialLibrary& l) { return l.readable && sameFile(l.path, target); });
  if (inputsOwn) {
    // Beside the input, so its libraries and their textures resolve as they are.
    files.libraryNames = document.materialLibraries;
    return files;
  }
  textures.reserve(target);
  CompanionFile library{target, {}, {}};
  if (generated) {
    library.text = materialsText(document, textures);
  }
  files.libraryNames.push_back(target.filename().generic_string());
  for (std::size_t k = 0; k < libraries.size(); ++k) {
    if (libraries[k].readable) {
      library.text += carriedText(libraries[k], textures);
    } else if (k < document.materialLibraries.size()) {
      files.libraryNames.push_back(relocatedLibrary(document.materialLibraries[k], document.source, output));
    }
  }
  files.library = std::move(library);
  return files;
}

}  // namespace arap
