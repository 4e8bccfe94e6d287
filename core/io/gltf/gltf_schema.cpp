#include "io/gltf/gltf_schema.h"

#include "scene/message.h"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <vector>

namespace easel {
namespace {

using nlohmann::json;

// Index: an array index (node, mesh, accessor ...): tinygltf keeps them as int, so anything from 2^31 on
// would wrap. Uint: a byte offset, length or count (64 bits). IndexMap: an object whose members are all
// indices (primitive attributes and morph targets).
enum class Kind { Index, Uint, Number, Bool, String, Object, Array, IndexMap };

constexpr long long kMaxIndex = std::numeric_limits<int32_t>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A property's expected type and values; for arrays, `element` is the elements' type and the value
// constraints apply to each element; `fields` describes objects (the property itself, or each element of
// an array of objects).
struct Field {
    Field(const char* k, Kind kd, Kind el = Kind::Object, const std::vector<Field>* f = nullptr, size_t n = 0)
        : key(k), kind(kd), element(el), fields(f), exactSize(n) {}
    const char* key;
    Kind kind;
    Kind element;
    const std::vector<Field>* fields;
    size_t exactSize; // for fixed-size arrays (matrix, vectors); 0 = any
    size_t minItems = 0;
    std::vector<long long> oneOf;          // allowed integers (enumerations), empty = any
    std::vector<std::string> oneOfStrings; // allowed strings, empty = any
    double minimum = -kInf, maximum = kInf;
    bool exclusiveMinimum = false;

    Field in(double lo, double hi) const {
        Field f = *this;
        f.minimum = lo;
        f.maximum = hi;
        return f;
    }
    Field atLeast(double lo) const { return in(lo, kInf); }
    Field above(double lo) const {
        Field f = atLeast(lo);
        f.exclusiveMinimum = true;
        return f;
    }
    Field values(std::vector<long long> v) const {
        Field f = *this;
        f.oneOf = std::move(v);
        return f;
    }
    Field strings(std::vector<std::string> v) const {
        Field f = *this;
        f.oneOfStrings = std::move(v);
        return f;
    }
    Field items(size_t n) const {
        Field f = *this;
        f.minItems = n;
        return f;
    }
};

const char* kindName(Kind k) {
    switch (k) {
    case Kind::Index:
        return "a non-negative integer";
    case Kind::Uint:
        return "a non-negative integer";
    case Kind::Number:
        return "a number";
    case Kind::Bool:
        return "a boolean";
    case Kind::String:
        return "a string";
    case Kind::Object:
    case Kind::IndexMap:
        return "an object";
    case Kind::Array:
        return "an array";
    }
    return "?";
}

const char* typeName(const json& j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean";
    if (j.is_number_integer() && !j.is_number_unsigned() && j.get<long long>() < 0)
        return "a negative integer";
    if (j.is_number_float()) {
        // 2^64 and 1e308 are read as doubles: they are whole numbers too large, not fractions.
        const double x = j.get<double>();
        if (!std::isfinite(x) || std::fabs(x) >= 9.2e18) return "a number too large for an integer";
        if (x == std::floor(x)) return "a number with a decimal point or an exponent, not an integer";
        return "a fractional number";
    }
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_array()) return "an array";
    return "an object";
}

bool isUint(const json& j) {
    return j.is_number_unsigned() || (j.is_number_integer() && j.get<long long>() >= 0);
}

bool matches(const json& j, Kind k) {
    switch (k) {
    case Kind::Index:
    case Kind::Uint:
        return isUint(j);
    case Kind::Number:
        return j.is_number();
    case Kind::Bool:
        return j.is_boolean();
    case Kind::String:
        return j.is_string();
    case Kind::Object:
    case Kind::IndexMap:
        return j.is_object();
    case Kind::Array:
        return j.is_array();
    }
    return false;
}

std::string join(const std::vector<long long>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i)
        s += (i == 0 ? "" : i + 1 == v.size() ? " or " : ", ") + std::to_string(v[i]);
    return s;
}
std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : i + 1 == v.size() ? " or " : ", ") + v[i];
    return s;
}

std::string rangeText(const Field& f) {
    auto num = [](double x) {
        json j = x;
        if (x == std::floor(x) && std::fabs(x) < 1e15) j = static_cast<long long>(x);
        return j.dump();
    };
    if (f.maximum == kInf) return (f.exclusiveMinimum ? "more than " : "at least ") + num(f.minimum);
    return "from " + num(f.minimum) + " to " + num(f.maximum);
}

// The value constraints of one scalar (the property, or an element of a number/index array).
std::optional<std::string> checkScalar(const json& j, Kind k, const Field& f, const std::string& ptr) {
    if (!matches(j, k)) return ptr + ": expected " + kindName(k) + ", found " + typeName(j);
    if (k == Kind::Index && j.get<unsigned long long>() > static_cast<unsigned long long>(kMaxIndex))
        return ptr + ": " + j.dump() + " is too large (at most " + std::to_string(kMaxIndex) + ")";
    if (!f.oneOf.empty() && (k == Kind::Index || k == Kind::Uint)) {
        bool found = false;
        for (long long v : f.oneOf)
            found = found || (j.get<unsigned long long>() == static_cast<unsigned long long>(v));
        if (!found) return ptr + ": " + j.dump() + " is not allowed (" + join(f.oneOf) + ")";
    }
    if (!f.oneOfStrings.empty() && k == Kind::String) {
        const std::string s = j.get<std::string>();
        bool found = false;
        for (const auto& v : f.oneOfStrings) found = found || s == v;
        if (!found) return ptr + ": '" + quoteExcerpt(s) + "' is not allowed (" + join(f.oneOfStrings) + ")";
    }
    // glTF numbers are 32-bit floats: a larger one would turn into Inf (or undefined behaviour) when read.
    if (k == Kind::Number && !(std::fabs(j.get<double>()) <= std::numeric_limits<float>::max()))
        return ptr + ": " + j.dump() + " is out of range for a 32-bit float";
    if (j.is_number() && (f.minimum != -kInf || f.maximum != kInf)) {
        const double x = j.get<double>();
        const bool low = f.exclusiveMinimum ? !(x > f.minimum) : !(x >= f.minimum);
        if (low || !(x <= f.maximum))
            return ptr + ": " + j.dump() + " is out of range (" + rangeText(f) + ")";
    }
    return std::nullopt;
}

std::optional<std::string> checkObject(const json& obj, const std::vector<Field>& fields,
                                       const std::string& ptr);

std::optional<std::string> checkIndexMap(const json& j, const std::string& ptr) {
    const Field any{"", Kind::Index};
    for (auto it = j.begin(); it != j.end(); ++it)
        if (auto e = checkScalar(*it, Kind::Index, any, ptr + "/" + it.key())) return e;
    return std::nullopt;
}

std::optional<std::string> checkValue(const json& j, const Field& f, const std::string& ptr) {
    if (!matches(j, f.kind)) return ptr + ": expected " + kindName(f.kind) + ", found " + typeName(j);
    if (f.kind == Kind::Array) {
        if (f.exactSize && j.size() != f.exactSize)
            return ptr + ": expected " + std::to_string(f.exactSize) + " elements, found " +
                   std::to_string(j.size());
        if (j.size() < f.minItems)
            return ptr + ": expected at least " + std::to_string(f.minItems) + " element(s), found " +
                   std::to_string(j.size());
        for (size_t i = 0; i < j.size(); ++i) {
            std::string p = ptr + "/" + std::to_string(i);
            if (f.element == Kind::Object) {
                if (!j[i].is_object()) return p + ": expected an object, found " + typeName(j[i]);
                if (f.fields)
                    if (auto e = checkObject(j[i], *f.fields, p)) return e;
            } else if (f.element == Kind::IndexMap) {
                if (!j[i].is_object()) return p + ": expected an object, found " + typeName(j[i]);
                if (auto e = checkIndexMap(j[i], p)) return e;
            } else if (auto e = checkScalar(j[i], f.element, f, p)) {
                return e;
            }
        }
        return std::nullopt;
    }
    if (f.kind == Kind::Object) return f.fields ? checkObject(j, *f.fields, ptr) : std::nullopt;
    if (f.kind == Kind::IndexMap) return checkIndexMap(j, ptr);
    return checkScalar(j, f.kind, f, ptr);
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

Field indices(const char* key) {
    return {key, Kind::Array, Kind::Index};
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
Field index(const char* key) {
    return {key, Kind::Index};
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

const std::vector<long long> kComponentTypes = {5120, 5121, 5122, 5123, 5125, 5126};
const std::vector<std::string> kAccessorTypes = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};

const std::vector<Field> kTextureTransform = {numbers("offset", 2), number("rotation"), numbers("scale", 2),
                                              index("texCoord")};
const std::vector<Field> kTextureInfoExtensions = {object("KHR_texture_transform", &kTextureTransform)};
const std::vector<Field> kTextureInfo = {index("index"), index("texCoord"), number("scale"),
                                         number("strength").in(0, 1),
                                         object("extensions", &kTextureInfoExtensions)};
const std::vector<Field> kPbr = {numbers("baseColorFactor", 4).in(0, 1),
                                 object("baseColorTexture", &kTextureInfo), number("metallicFactor").in(0, 1),
                                 number("roughnessFactor").in(0, 1),
                                 object("metallicRoughnessTexture", &kTextureInfo)};
const std::vector<Field> kEmissiveStrength = {number("emissiveStrength").atLeast(0)};
const std::vector<Field> kMaterialExtensions = {
    object("KHR_materials_emissive_strength", &kEmissiveStrength)};
const std::vector<Field> kMaterial = {string("name"),
                                      object("pbrMetallicRoughness", &kPbr),
                                      object("normalTexture", &kTextureInfo),
                                      object("occlusionTexture", &kTextureInfo),
                                      object("emissiveTexture", &kTextureInfo),
                                      numbers("emissiveFactor", 3).in(0, 1),
                                      string("alphaMode").strings({"OPAQUE", "MASK", "BLEND"}),
                                      number("alphaCutoff").atLeast(0),
                                      boolean("doubleSided"),
                                      object("extensions", &kMaterialExtensions)};
const std::vector<Field> kDraco = {index("bufferView"), {"attributes", Kind::IndexMap}};
const std::vector<Field> kPrimitiveExtensions = {object("KHR_draco_mesh_compression", &kDraco)};
const std::vector<Field> kPrimitive = {{"attributes", Kind::IndexMap},
                                       index("indices"),
                                       index("material"),
                                       uint("mode").values({0, 1, 2, 3, 4, 5, 6}),
                                       {"targets", Kind::Array, Kind::IndexMap},
                                       object("extensions", &kPrimitiveExtensions)};
const std::vector<Field> kMesh = {string("name"), objects("primitives", &kPrimitive).items(1),
                                  numbers("weights")};
const std::vector<Field> kNodeLight = {index("light")};
const std::vector<Field> kNodeExtensions = {object("KHR_lights_punctual", &kNodeLight)};
const std::vector<Field> kNode = {string("name"),
                                  indices("children"),
                                  index("mesh"),
                                  index("camera"),
                                  index("skin"),
                                  numbers("matrix", 16),
                                  numbers("translation", 3),
                                  numbers("rotation", 4).in(-1, 1),
                                  numbers("scale", 3),
                                  numbers("weights"),
                                  object("extensions", &kNodeExtensions)};
const std::vector<Field> kScene = {string("name"), indices("nodes")};
const std::vector<Field> kSparseIndices = {index("bufferView"), index("byteOffset"),
                                           uint("componentType").values({5121, 5123, 5125})};
const std::vector<Field> kSparseValues = {index("bufferView"), index("byteOffset")};
const std::vector<Field> kSparse = {index("count").atLeast(1), object("indices", &kSparseIndices),
                                    object("values", &kSparseValues)};
const std::vector<Field> kAccessor = {
    index("bufferView"),   uint("byteOffset"),       uint("componentType").values(kComponentTypes),
    boolean("normalized"), uint("count").atLeast(1), string("type").strings(kAccessorTypes),
    numbers("max"),        numbers("min"),           object("sparse", &kSparse)};
const std::vector<Field> kBufferView = {index("buffer"), uint("byteOffset"), uint("byteLength").atLeast(1),
                                        uint("byteStride").in(4, 252), uint("target").values({34962, 34963})};
const std::vector<Field> kBuffer = {string("uri"), uint("byteLength").atLeast(1)};
const std::vector<Field> kImage = {string("uri"), string("mimeType"), index("bufferView"), string("name")};
const std::vector<Field> kTexture = {index("sampler"), index("source"), string("name")};
const std::vector<Field> kSampler = {
    uint("magFilter").values({9728, 9729}), uint("minFilter").values({9728, 9729, 9984, 9985, 9986, 9987}),
    uint("wrapS").values({33071, 33648, 10497}), uint("wrapT").values({33071, 33648, 10497})};
const std::vector<Field> kPerspective = {number("yfov").above(0), number("aspectRatio").above(0),
                                         number("znear").above(0), number("zfar").above(0)};
const std::vector<Field> kOrthographic = {number("xmag"), number("ymag"), number("znear").atLeast(0),
                                          number("zfar").above(0)};
const std::vector<Field> kCamera = {string("type").strings({"perspective", "orthographic"}), string("name"),
                                    object("perspective", &kPerspective),
                                    object("orthographic", &kOrthographic)};
const std::vector<Field> kSkin = {index("inverseBindMatrices"), index("skeleton"), indices("joints")};
const std::vector<Field> kChannelTarget = {index("node"), string("path")};
const std::vector<Field> kChannel = {index("sampler"), object("target", &kChannelTarget)};
const std::vector<Field> kAnimationSampler = {index("input"), index("output"), string("interpolation")};
const std::vector<Field> kAnimation = {objects("channels", &kChannel),
                                       objects("samplers", &kAnimationSampler)};
const std::vector<Field> kSpot = {number("innerConeAngle").atLeast(0),
                                  number("outerConeAngle").in(0, 1.5707963267948966)};
const std::vector<Field> kLight = {string("name"),
                                   string("type").strings({"directional", "point", "spot"}),
                                   numbers("color", 3).in(0, 1),
                                   number("intensity").atLeast(0),
                                   number("range").above(0),
                                   object("spot", &kSpot)};
const std::vector<Field> kLights = {objects("lights", &kLight)};
const std::vector<Field> kRootExtensions = {object("KHR_lights_punctual", &kLights)};
const std::vector<Field> kAsset = {string("version"), string("minVersion"), string("generator")};
const std::vector<Field> kRoot = {object("asset", &kAsset),
                                  index("scene"),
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
                                  objects("skins", &kSkin),
                                  objects("animations", &kAnimation),
                                  {"extensionsUsed", Kind::Array, Kind::String},
                                  {"extensionsRequired", Kind::Array, Kind::String},
                                  object("extensions", &kRootExtensions)};

int componentCount(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

const json& arrayOf(const json& doc, const char* key) {
    static const json empty = json::array();
    auto it = doc.find(key);
    return it == doc.end() ? empty : *it;
}

uint64_t u64(const json& obj, const char* key, uint64_t def = 0) {
    auto it = obj.find(key);
    return it == obj.end() ? def : it->get<uint64_t>();
}

std::string ptrOf(const char* collection, size_t i) {
    return std::string("/") + collection + "/" + std::to_string(i);
}

std::string refers(const char* what, uint64_t index, size_t count) {
    return std::string(what) + " " + std::to_string(index) + " does not exist (" + std::to_string(count) +
           ")";
}

} // namespace

std::optional<std::string> checkJsonDepth(std::string_view text, size_t maxDepth) {
    size_t depth = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\')
                ++i; // the escaped character cannot end the string
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > maxDepth)
                return "JSON nested deeper than " + std::to_string(maxDepth) + " levels (at byte " +
                       std::to_string(i) + "); refused before parsing";
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::nullopt;
}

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

std::optional<std::string> checkGltfRanges(const json& doc, std::optional<uint64_t> glbBinSize) {
    const json& buffers = arrayOf(doc, "buffers");
    std::vector<uint64_t> bufferLength(buffers.size(), 0);
    for (size_t i = 0; i < buffers.size(); ++i) {
        const json& b = buffers[i];
        const std::string p = ptrOf("buffers", i);
        if (!b.contains("byteLength")) return p + "/byteLength: missing";
        bufferLength[i] = u64(b, "byteLength");
        if (!b.contains("uri")) {
            if (i != 0 || !glbBinSize) return p + "/uri: missing (only a GLB's first buffer may omit it)";
            if (bufferLength[i] > *glbBinSize)
                return p + "/byteLength: " + std::to_string(bufferLength[i]) +
                       " bytes, but the GLB's BIN chunk holds " + std::to_string(*glbBinSize);
        }
    }
    const json& views = arrayOf(doc, "bufferViews");
    std::vector<std::string> viewOutside(views.size());
    for (size_t i = 0; i < views.size(); ++i) {
        const json& v = views[i];
        const std::string p = ptrOf("bufferViews", i);
        if (!v.contains("buffer")) return p + "/buffer: missing";
        if (!v.contains("byteLength")) return p + "/byteLength: missing";
        const uint64_t buffer = u64(v, "buffer"), offset = u64(v, "byteOffset"),
                       length = u64(v, "byteLength");
        if (buffer >= buffers.size()) return p + "/buffer: " + refers("buffer", buffer, buffers.size());
        const uint64_t size = bufferLength[buffer];
        // offset + length <= size, without computing a sum that could wrap. A view nothing reads may lie
        // past its buffer (files in the wild have them); the accessor reader refuses one that is read, with
        // the reading element's path, and images are checked below.
        if (offset > size || length > size - offset)
            viewOutside[i] = "buffer view " + std::to_string(i) + " (bytes " + std::to_string(offset) +
                             " + " + std::to_string(length) + ") lies past the end of buffer " +
                             std::to_string(buffer) + " (" + std::to_string(size) + " bytes)";
        if (v.contains("byteStride") && u64(v, "byteStride") % 4 != 0)
            return p + "/byteStride: " + std::to_string(u64(v, "byteStride")) + " is not a multiple of 4";
    }
    const json& accessors = arrayOf(doc, "accessors");
    for (size_t i = 0; i < accessors.size(); ++i) {
        const json& a = accessors[i];
        const std::string p = ptrOf("accessors", i);
        if (!a.contains("componentType")) return p + "/componentType: missing";
        if (!a.contains("count")) return p + "/count: missing";
        if (!a.contains("type")) return p + "/type: missing";
        const int components = componentCount(a["type"].get<std::string>());
        for (const char* key : {"min", "max"})
            if (a.contains(key) && a[key].size() != static_cast<size_t>(components))
                return p + "/" + key + ": " + std::to_string(a[key].size()) + " values, but a " +
                       a["type"].get<std::string>() + " accessor needs " + std::to_string(components);
        const uint64_t ct = u64(a, "componentType");
        if (a.value("normalized", false) && (ct == 5126 || ct == 5125))
            return p + "/normalized: a " + std::string(ct == 5126 ? "FLOAT" : "UNSIGNED_INT") +
                   " accessor cannot be normalized";
        if (a.contains("bufferView") && u64(a, "bufferView") >= views.size())
            return p + "/bufferView: " + refers("buffer view", u64(a, "bufferView"), views.size());
        if (a.contains("sparse")) {
            const json& s = a["sparse"];
            const std::string sp = p + "/sparse";
            if (!s.contains("count")) return sp + "/count: missing";
            if (u64(s, "count") > u64(a, "count"))
                return sp + "/count: " + std::to_string(u64(s, "count")) +
                       " substitutions, but the accessor has " + std::to_string(u64(a, "count")) +
                       " elements";
            for (const char* part : {"indices", "values"}) {
                if (!s.contains(part)) return sp + "/" + part + ": missing";
                const json& x = s[part];
                if (!x.contains("bufferView")) return sp + "/" + part + "/bufferView: missing";
                if (u64(x, "bufferView") >= views.size())
                    return sp + "/" + part +
                           "/bufferView: " + refers("buffer view", u64(x, "bufferView"), views.size());
            }
            if (!s["indices"].contains("componentType")) return sp + "/indices/componentType: missing";
        }
    }
    // Primitive references that tinygltf follows itself (with messages that would not name the element).
    const json& meshes = arrayOf(doc, "meshes");
    for (size_t m = 0; m < meshes.size(); ++m) {
        const json& prims = arrayOf(meshes[m], "primitives");
        for (size_t k = 0; k < prims.size(); ++k) {
            const json& pr = prims[k];
            const std::string p = ptrOf("meshes", m) + "/primitives/" + std::to_string(k);
            auto accessorRef = [&](const json& j, const std::string& where) -> std::optional<std::string> {
                if (j.get<uint64_t>() >= accessors.size())
                    return where + ": accessor " + j.dump() + " does not exist (" +
                           std::to_string(accessors.size()) + " accessors)";
                return std::nullopt;
            };
            // A Draco-compressed primitive's accessors have no buffer view: the decoder fills them.
            const bool draco =
                pr.contains("extensions") && pr["extensions"].contains("KHR_draco_mesh_compression");
            if (draco && pr["extensions"]["KHR_draco_mesh_compression"].contains("bufferView")) {
                const uint64_t v = u64(pr["extensions"]["KHR_draco_mesh_compression"], "bufferView");
                if (v >= views.size())
                    return p + "/extensions/KHR_draco_mesh_compression/bufferView: " +
                           refers("buffer view", v, views.size());
            }
            if (pr.contains("indices")) {
                if (auto e = accessorRef(pr["indices"], p + "/indices")) return e;
                if (!draco && !accessors[pr["indices"].get<size_t>()].contains("bufferView"))
                    return p + "/indices: accessor " + pr["indices"].dump() +
                           " has no buffer view (indices need one)";
            }
            if (!pr.contains("attributes")) return p + "/attributes: missing";
            for (auto it = pr["attributes"].begin(); it != pr["attributes"].end(); ++it)
                if (auto e = accessorRef(*it, p + "/attributes/" + it.key())) return e;
            const json& targets = arrayOf(pr, "targets");
            for (size_t t = 0; t < targets.size(); ++t)
                for (auto it = targets[t].begin(); it != targets[t].end(); ++it)
                    if (auto e = accessorRef(*it, p + "/targets/" + std::to_string(t) + "/" + it.key()))
                        return e;
        }
    }
    const json& images = arrayOf(doc, "images");
    for (size_t i = 0; i < images.size(); ++i) {
        const json& im = images[i];
        const std::string p = ptrOf("images", i);
        const bool uri = im.contains("uri"), view = im.contains("bufferView");
        if (uri == view) return p + ": needs exactly one of 'uri' and 'bufferView'";
        if (view) {
            if (u64(im, "bufferView") >= views.size())
                return p + "/bufferView: " + refers("buffer view", u64(im, "bufferView"), views.size());
            if (!im.contains("mimeType")) return p + "/mimeType: missing (required with a bufferView)";
            if (!viewOutside[u64(im, "bufferView")].empty())
                return p + "/bufferView: " + viewOutside[u64(im, "bufferView")];
        }
    }
    return std::nullopt;
}

std::optional<std::string> percentDecode(const std::string& uri) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        if (i + 2 >= uri.size() || hex(uri[i + 1]) < 0 || hex(uri[i + 2]) < 0) return std::nullopt;
        out += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
        i += 2;
    }
    return out;
}

std::optional<std::string> checkGltfUris(const json& doc) {
    for (const char* collection : {"buffers", "images"}) {
        const json& items = arrayOf(doc, collection);
        for (size_t i = 0; i < items.size(); ++i) {
            auto it = items[i].find("uri");
            if (it == items[i].end()) continue;
            const std::string p = ptrOf(collection, i) + "/uri";
            const std::string uri = it->get<std::string>();
            if (uri.rfind("data:", 0) == 0) continue;
            const std::string shown = uri.size() > 80 ? uri.substr(0, 80) + "..." : uri;
            if (uri.empty()) return p + ": empty URI";
            auto decoded = percentDecode(uri);
            if (!decoded) return p + ": '" + shown + "' has a malformed percent escape";
            const std::string& d = *decoded;
            if (d.find('\0') != std::string::npos) return p + ": '" + shown + "' contains a NUL character";
            // A scheme ("file:", "http:") is letters, digits, + - . before the first ':' and any '/'.
            const size_t colon = d.find(':');
            if (colon != std::string::npos && d.find_first_of("/\\") > colon)
                return p + ": '" + shown + "' names a scheme; only data: URIs and relative paths are read";
            if (d[0] == '/' || d[0] == '\\')
                return p + ": '" + shown + "' is an absolute path; only files in the scene's folder are read";
            size_t start = 0;
            while (start <= d.size()) {
                const size_t end = std::min(d.find_first_of("/\\", start), d.size());
                if (d.compare(start, end - start, "..") == 0)
                    return p + ": '" + shown +
                           "' leaves the scene's folder (\"..\"); only files in the folder " +
                           "or below it are read";
                start = end + 1;
            }
        }
    }
    return std::nullopt;
}

} // namespace easel
