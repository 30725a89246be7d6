#pragma once
/// Reading vertex selectors from parsed JSON, for the scene reader and VertexSelector::parse; and how a JSON value
/// is named in the messages of both.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "arap/vertex_selector.h"

namespace arap {

/// A JSON value as a message names it: "the string \"x\"", "an array of 2 elements", "the number 1.5".
std::string describeJson(const nlohmann::json& value);

/// True when `value`, written where a vertex list goes, is a selector rather than ids: an object, or an array that
/// holds an object.
bool isSelectorJson(const nlohmann::json& value);

/// True when the object `value` holds one of the selector kind keys (box, sphere, plane, lowest, highest, rings,
/// file).
bool namesSelectorKind(const nlohmann::json& value);

/// Reads the selector `value` (an object, or an array of objects for their union). Messages read
/// `<file>: <path>.<key>: <problem>` (`file` may be empty, then `<path>.<key>: <problem>`); a "file" selector's
/// path is resolved against `folder` and the file read now. Throws InputError for every problem listed in
/// VertexSelector::parse.
VertexSelector readVertexSelector(const nlohmann::json& value, const std::string& file, const std::string& path,
                                  const std::filesystem::path& folder);

}  // namespace arap
