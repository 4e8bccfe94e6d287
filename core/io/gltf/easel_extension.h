#pragma once
// The EASEL_stylization glTF extension (documented in docs/file-format.md): Easel's art-direction data at
// the level where it belongs (root: style, parameters, tracks, timeline; material: painterly/proxy data;
// primitive: painted-value keys; node: visibility). Floating-point values survive bit-exactly: numbers are
// written with round-trip precision and bulk key data lives in binary accessors.
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace easel {

inline constexpr int kEaselExtensionVersion = 2; // 2: the stylization's scene-wide "controls"

// One painted-value key as it appears in a primitive's extension; its data lives in two accessors
// (vertices: SCALAR UNSIGNED_INT source-vertex indices; values: VEC3 FLOAT). -1 = the key is empty.
struct PrimitiveKeyRecord {
    ControlMap map = ControlMap::Pigment;
    size_t indexInMap = 0;
    double time = 0.0;
    Interpolation interpolation = Interpolation::Linear;
    int verticesAccessor = -1;
    int valuesAccessor = -1;
};
struct PrimitiveKeyData {
    std::vector<PrimitiveKeyRecord> keys;
};

// Readers throw std::runtime_error naming the JSON pointer and the problem.
PrimitiveKeyData readPrimitiveExtension(const nlohmann::json& ext, const std::string& ptr);
nlohmann::json writePrimitiveExtension(const std::vector<PrimitiveKeyRecord>& keys);

// Declared parameter values are validated through their declarations (style/param_json.h); values that
// were clamped, rounded or replaced are reported in `warnings` (by JSON pointer), wrong types refused.
void readMaterialExtension(const nlohmann::json& ext, const std::string& ptr, size_t textureCount,
                           Material& m, std::vector<std::string>* warnings = nullptr);
nlohmann::json writeMaterialExtension(const Material& m);

void readNodeExtension(const nlohmann::json& ext, const std::string& ptr, Node& n);
nlohmann::json writeNodeExtension(const Node& n); // null when there is nothing to write

// Call after the materials are read (tracks name them); warnings go to s.warnings.
void readSceneExtension(const nlohmann::json& ext, const std::string& ptr, Scene& s);
nlohmann::json writeSceneExtension(const Scene& s);

nlohmann::json paramToJson(const ParamValue& v);
ParamValue paramFromJson(const nlohmann::json& j, const std::string& ptr);

const char* interpolationKeyword(Interpolation i);

} // namespace easel
