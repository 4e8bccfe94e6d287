#pragma once
// Structural type check of a glTF 2.0 JSON document, before tinygltf (which ignores many wrong types)
// reads it: every property Easel reads must have the type the specification gives it.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace easel {

// Returns "JSON-pointer: problem" for the first property whose type is wrong, or nullopt.
std::optional<std::string> checkGltfTypes(const nlohmann::json& document);

} // namespace easel
