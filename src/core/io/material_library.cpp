#include "material_library.h"

#include <system_error>

#include "arap/errors.h"
#include "text_file.h"

namespace arap {

bool isTextureStatement(std::string_view keyword) {
  return keyword.substr(0, 4) == "map_" || keyword == "bump" || keyword == "disp" || keyword == "decal" ||
         keyword == "refl" || keyword == "norm";
}

MaterialLibrary readMaterialLibrary(const std::filesystem::path& path, const std::string& where,
                                    std::vector<std::string>& warnings) {
  MaterialLibrary library;
  library.path = path;
  std::vector<Material>& materials = library.materials;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    warnings.push_back(where + ": the material library " + path.string() +
                       " does not exist; the mesh is shown without its materials, and the output still names it.");
    return library;
  }
  std::string& text = library.text;
  try {
    text = readTextFile(path, "material library");
  } catch (const InputError& problem) {
    warnings.push_back(where + ": the material library could not be read (" + problem.what() +
                       "); the mesh is shown without its materials, and the output still names it.");
    return library;
  }
  library.readable = true;
  for (const TextLine& line : tokenizedLines(text)) {
    const std::string_view keyword = line.tokens[0];
    const auto place = path.string() + ": line " + std::to_string(line.number) + ": ";
    if (keyword == "newmtl") {
      if (line.tokens.size() < 2) {
        warnings.push_back(place + "'newmtl' names no material; the statement is ignored.");
        continue;
      }
      Material material;
      material.name = std::string(line.tokens[1]);
      materials.push_back(std::move(material));
    } else if (keyword == "Kd" && !materials.empty()) {
      Eigen::Vector3f colour;
      bool valid = line.tokens.size() >= 4;
      for (int k = 0; valid && k < 3; ++k) {
        const auto value = parseFiniteDouble(line.tokens[k + 1]);
        valid = value.has_value();
        if (valid) colour[k] = static_cast<float>(*value);
      }
      if (!valid) {
        warnings.push_back(place + "the diffuse colour should be 'Kd r g b', but the line reads " +
                           quoteTokens(line.tokens) + "; the material keeps its default colour.");
        continue;
      }
      materials.back().diffuse = colour;
    } else if (keyword == "map_Kd" && !materials.empty() && line.tokens.size() >= 2) {
      // Options (-s 1 1 1, -clamp on …) come first; the file name is the last word.
      materials.back().diffuseTexture = path.parent_path() / std::string(line.tokens.back());
    }
  }
  return library;
}

}  // namespace arap
