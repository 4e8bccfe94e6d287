#pragma once
// Internal to the glTF importer (gltf_import.cpp): the front end that runs before tinygltf sees a byte. The
// GLB container's chunks, the extensions a file requires, and the counts of its top-level arrays against
// the limits below (docs/reliability.md, "Limits"), so that no later step's work or memory is sized by a
// count the file merely claims.
#include "scene/message.h" // plainJsonMessage

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace easel::gltfread {

// The most elements of each top-level array a scene may have. A node costs the editor an outliner row, a
// transform and a pass over every tree walk; 100,000 nodes load in seconds, a million would take minutes.
inline constexpr size_t kMaxNodes = 100'000;
// Meshes, materials, textures, images, cameras, skins, animations, accessors, buffer views and buffers.
inline constexpr size_t kMaxArrayElements = 1'000'000;
// Primitives of one mesh, channels and samplers of one animation, joints of one skin.
inline constexpr size_t kMaxNestedElements = 1'000'000;

struct GlbChunks {
    std::string json;
    std::optional<uint64_t> binSize; // the BIN chunk's length; nullopt without one
};

// The JSON chunk of a GLB container and the size of its BIN chunk, after checking the header and the
// chunk headers against the file's size (all sums in 64 bits).
GlbChunks glbChunks(const std::vector<unsigned char>& bytes);

// `bytes` (a GLB container, checked by glbChunks) with its JSON chunk replaced by `json`.
std::vector<unsigned char> replaceGlbJson(const std::vector<unsigned char>& bytes, const std::string& json);

// Refuses a file whose required extensions Easel does not implement (EXT_meshopt_compression, for
// example; Draco is decoded, PBR shading extensions are kept: gltf_extensions.h).
void checkExtensionsRequired(const nlohmann::json& doc);

// Refuses a document whose arrays hold more elements than the limits above, naming the array.
void checkGltfCounts(const nlohmann::json& doc);

// The first line of a library's message, of bounded length (scene/message.h).
std::string firstLine(const std::string& s);

} // namespace easel::gltfread
