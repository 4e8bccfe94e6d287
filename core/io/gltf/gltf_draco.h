#pragma once
// Internal to the glTF importer (gltf_import.cpp): KHR_draco_mesh_compression. Each compressed primitive's
// Draco buffer view is decoded with Draco (libdraco) and its decoded indices and attributes are put in new
// buffers and buffer views of the tinygltf model, which its accessors then name; the accessor reader
// (gltf_accessor.h) checks them like any other data. Easel decodes them itself rather than through
// tinygltf's TINYGLTF_ENABLE_DRACO, which indexes buffer views, accessors and Draco attributes without
// checking them: here every reference is checked and every refusal names the field.
//
// Export writes uncompressed meshes and does not list the extension (docs/file-format.md).
#include "io/gltf/tinygltf_config.h"

#include <nlohmann/json.hpp>

#include <optional>

namespace easel::gltfread {

inline constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";

// Decodes every primitive of `doc` (the file's JSON, as `model` was read from it) that has the extension.
// Throws a FileError ("POINTER: problem") for a reference that does not exist, data Draco cannot decode, or
// decoded data that does not match the primitive's accessors (count, components).
void decodeDracoPrimitives(tinygltf::Model& model, const nlohmann::json& doc);

// tinygltf refuses a primitive whose indices accessor has no buffer view, as a Draco primitive's has (the
// data is in the compressed buffer view). Returns a copy of `doc` for tinygltf to read in which each such
// accessor names its primitive's Draco buffer view (decodeDracoPrimitives then points it at the decoded
// indices), or nullopt when no accessor needs it. Call after checkGltfRanges (the views exist).
std::optional<nlohmann::json> dracoDocumentForTinygltf(const nlohmann::json& doc);

} // namespace easel::gltfread
