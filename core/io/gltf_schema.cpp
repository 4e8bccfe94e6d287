#include "io/gltf_schema.h"

#include <initializer_list>
#include <vector>

namespace easel {
namespace {

using nlohmann::json;

enum class Kind { Uint, Number, Bool, String, Object, Array };

// A property's expected type; for arrays, `element` is the elements' type; `fields` describes objects
// (the property itself, or each element of an array of objects).
struct Field {
    const char* key;
    Kind kind;
    Kind element = Kind::Object;
    const std::vector<Field>* fields = nullptr;
    size_t exactSize = 0; // for fixed-size number arrays (matrix, vectors); 0 = any
};

const char* kindName(Kind k) {
    switch (k) {
    case Kind::Uint:
        return "a non-negative integer";
    case Kind::Number:
        return "a number";
    case Kind::Bool:
        return "a boolean";
    case Kind::String:
        return "a string";
    case Kind::Object:
        return "an object";
    case Kind::Array:
        return "an array";
    }
    return "?";
}

const char* typeName(const json& j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean";
    if (j.is_number_integer() && j.get<long long>() < 0) return "a negative integer";
    if (j.is_number_float()) return "a fractional number";
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_array()) return "an array";
    return "an object";
}

bool matches(const json& j, Kind k) {
    switch (k) {
    case Kind::Uint:
        return j.is_number_unsigned() || (j.is_number_integer() && j.get<long long>() >= 0);
    case Kind::Number:
        return j.is_number();
    case Kind::Bool:
        return j.is_boolean();
    case Kind::String:
        return j.is_string();
    case Kind::Object:
        return j.is_object();
    case Kind::Array:
        return j.is_array();
    }
    return false;
}

std::optional<std::string> checkObject(const json& obj, const std::vector<Field>& fields,
                                       const std::string& ptr);

std::optional<std::string> checkValue(const json& j, const Field& f, const std::string& ptr) {
    if (!matches(j, f.kind)) return ptr + ": expected " + kindName(f.kind) + ", found " + typeName(j);
    if (f.kind == Kind::Array) {
        if (f.exactSize && j.size() != f.exactSize)
            return ptr + ": expected " + std::to_string(f.exactSize) + " elements, found " +
                   std::to_string(j.size());
        for (size_t i = 0; i < j.size(); ++i) {
            std::string p = ptr + "/" + std::to_string(i);
            if (!matches(j[i], f.element))
                return p + ": expected " + kindName(f.element) + ", found " + typeName(j[i]);
            if (f.element == Kind::Object && f.fields)
                if (auto e = checkObject(j[i], *f.fields, p)) return e;
        }
    } else if (f.kind == Kind::Object && f.fields) {
        return checkObject(j, *f.fields, ptr);
    }
    return std::nullopt;
}

std::optional<std::string> checkObject(const json& obj, const std::vector<Field>& fields,
                                       const std::string& ptr) {
    for (const Field& f : fields) {
        auto it = obj.find(f.key);
        if (it == obj.end()) continue;
        if (auto e = checkValue(*it, f, ptr + "/" + f.key)) return e;
    }
    return std::nullopt;
}

Field uintArray(const char* key) {
    return {key, Kind::Array, Kind::Uint};
}
Field numbers(const char* key, size_t n = 0) {
    return {key, Kind::Array, Kind::Number, nullptr, n};
}
Field object(const char* key, const std::vector<Field>* f = nullptr) {
    return {key, Kind::Object, Kind::Object, f};
}
Field objects(const char* key, const std::vector<Field>* f) {
    return {key, Kind::Array, Kind::Object, f};
}
Field uint(const char* key) {
    return {key, Kind::Uint};
}
Field number(const char* key) {
    return {key, Kind::Number};
}
Field string(const char* key) {
    return {key, Kind::String};
}
Field boolean(const char* key) {
    return {key, Kind::Bool};
}

const std::vector<Field> kTextureTransform = {numbers("offset", 2), number("rotation"), numbers("scale", 2),
                                              uint("texCoord")};
const std::vector<Field> kTextureInfoExtensions = {object("KHR_texture_transform", &kTextureTransform)};
const std::vector<Field> kTextureInfo = {uint("index"), uint("texCoord"), number("scale"), number("strength"),
                                         object("extensions", &kTextureInfoExtensions)};
const std::vector<Field> kPbr = {numbers("baseColorFactor", 4), object("baseColorTexture", &kTextureInfo),
                                 number("metallicFactor"), number("roughnessFactor"),
                                 object("metallicRoughnessTexture", &kTextureInfo)};
const std::vector<Field> kMaterial = {string("name"),
                                      object("pbrMetallicRoughness", &kPbr),
                                      object("normalTexture", &kTextureInfo),
                                      object("occlusionTexture", &kTextureInfo),
                                      object("emissiveTexture", &kTextureInfo),
                                      numbers("emissiveFactor", 3),
                                      string("alphaMode"),
                                      number("alphaCutoff"),
                                      boolean("doubleSided"),
                                      object("extensions")};
const std::vector<Field> kPrimitive = {
    object("attributes"),        uint("indices"),     uint("material"), uint("mode"),
    objects("targets", nullptr), object("extensions")};
const std::vector<Field> kMesh = {string("name"), objects("primitives", &kPrimitive), numbers("weights")};
const std::vector<Field> kNode = {string("name"),
                                  uintArray("children"),
                                  uint("mesh"),
                                  uint("camera"),
                                  uint("skin"),
                                  numbers("matrix", 16),
                                  numbers("translation", 3),
                                  numbers("rotation", 4),
                                  numbers("scale", 3),
                                  numbers("weights"),
                                  object("extensions")};
const std::vector<Field> kScene = {string("name"), uintArray("nodes")};
const std::vector<Field> kSparseIndices = {uint("bufferView"), uint("byteOffset"), uint("componentType")};
const std::vector<Field> kSparseValues = {uint("bufferView"), uint("byteOffset")};
const std::vector<Field> kSparse = {uint("count"), object("indices", &kSparseIndices),
                                    object("values", &kSparseValues)};
const std::vector<Field> kAccessor = {uint("bufferView"),    uint("byteOffset"), uint("componentType"),
                                      boolean("normalized"), uint("count"),      string("type"),
                                      numbers("max"),        numbers("min"),     object("sparse", &kSparse)};
const std::vector<Field> kBufferView = {uint("buffer"), uint("byteOffset"), uint("byteLength"),
                                        uint("byteStride"), uint("target")};
const std::vector<Field> kBuffer = {string("uri"), uint("byteLength")};
const std::vector<Field> kImage = {string("uri"), string("mimeType"), uint("bufferView"), string("name")};
const std::vector<Field> kTexture = {uint("sampler"), uint("source"), string("name")};
const std::vector<Field> kSampler = {uint("magFilter"), uint("minFilter"), uint("wrapS"), uint("wrapT")};
const std::vector<Field> kPerspective = {number("yfov"), number("aspectRatio"), number("znear"),
                                         number("zfar")};
const std::vector<Field> kOrthographic = {number("xmag"), number("ymag"), number("znear"), number("zfar")};
const std::vector<Field> kCamera = {string("type"), string("name"), object("perspective", &kPerspective),
                                    object("orthographic", &kOrthographic)};
const std::vector<Field> kAsset = {string("version"), string("minVersion"), string("generator")};
const std::vector<Field> kRoot = {object("asset", &kAsset),
                                  uint("scene"),
                                  objects("scenes", &kScene),
                                  objects("nodes", &kNode),
                                  objects("meshes", &kMesh),
                                  objects("materials", &kMaterial),
                                  objects("accessors", &kAccessor),
                                  objects("bufferViews", &kBufferView),
                                  objects("buffers", &kBuffer),
                                  objects("images", &kImage),
                                  objects("textures", &kTexture),
                                  objects("samplers", &kSampler),
                                  objects("cameras", &kCamera),
                                  {"extensionsUsed", Kind::Array, Kind::String},
                                  {"extensionsRequired", Kind::Array, Kind::String},
                                  object("extensions")};

} // namespace

std::optional<std::string> checkGltfTypes(const json& document) {
    if (!document.is_object()) return std::string("/: expected a JSON object, found ") + typeName(document);
    auto asset = document.find("asset");
    if (asset == document.end()) return std::string("/asset: missing (required by glTF 2.0)");
    if (auto e = checkObject(document, kRoot, "")) return e;
    auto version = asset->find("version");
    if (version == asset->end()) return std::string("/asset/version: missing");
    const std::string v = version->get<std::string>();
    if (v.rfind("2.", 0) != 0) return "/asset/version: glTF " + v + " is not supported (only 2.x)";
    return std::nullopt;
}

} // namespace easel
