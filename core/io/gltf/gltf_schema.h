#pragma once
// Checks of a glTF 2.0 JSON document made before tinygltf reads it (tinygltf ignores many wrong types,
// truncates large integers to int and trusts every range):
// - checkJsonDepth: a non-recursive scan of the text that refuses nesting deeper than kMaxJsonDepth, so no
//   recursive reader (tinygltf's JSON-to-Value conversion, nlohmann's dump) can overflow the stack;
// - checkGltfTypes: every property Easel or tinygltf reads has the type and the value range the
//   specification gives it (indices fit in 31 bits, enumerations, minimums, array lengths);
// - checkGltfRanges: cross-references in 64-bit arithmetic (buffer views inside their buffer, accessor
//   min/max lengths, sparse counts);
// - checkGltfUris: external URIs of buffers and images stay inside the scene's folder.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace easel {

// Deepest array/object nesting a glTF file may have. The structure of glTF itself needs 7 levels; the
// rest is for `extras` and extension values.
inline constexpr size_t kMaxJsonDepth = 64;

// Returns "JSON nested deeper than N levels (at byte B)" or nullopt. Strings (and their escapes) are
// skipped; the scan is linear and uses no recursion.
std::optional<std::string> checkJsonDepth(std::string_view text, size_t maxDepth = kMaxJsonDepth);

// Returns "JSON-pointer: problem" for the first property whose type or value is wrong, or nullopt.
std::optional<std::string> checkGltfTypes(const nlohmann::json& document);

// Returns "JSON-pointer: problem" for the first range that does not fit, or nullopt. `glbBinSize` is the
// size of the GLB BIN chunk (buffer 0 without a uri), or nullopt for a .gltf file. Call after
// checkGltfTypes.
std::optional<std::string> checkGltfRanges(const nlohmann::json& document,
                                           std::optional<uint64_t> glbBinSize);

// Returns "JSON-pointer: problem" for the first buffer or image URI that is absolute, names a scheme
// other than data:, or leaves the scene's folder ("..", also percent-encoded), or nullopt.
std::optional<std::string> checkGltfUris(const nlohmann::json& document);

// Percent-decoding of a URI (RFC 3986); nullopt for a malformed escape.
std::optional<std::string> percentDecode(const std::string& uri);

} // namespace easel
