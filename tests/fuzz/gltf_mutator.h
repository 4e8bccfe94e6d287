#pragma once
// The structure-aware side of the glTF harnesses (fuzz_gltf_struct.cpp, fuzz_glb_struct.cpp): a libFuzzer
// custom mutator that edits the glTF document rather than its bytes, and the run counters the harnesses
// print at exit.
//
// Random byte mutation of glTF JSON rarely stays valid JSON, and almost never keeps a file valid up to
// the animation reader (importAnimations runs after every mesh, skin and node was read). This mutator
// parses the input (a .gltf, or a GLB's JSON chunk with its BIN chunk kept as it is), picks one of the
// fields that size or locate data (an accessor's count, byteOffset, componentType, type, normalized,
// bufferView, sparse block; a buffer view's byteOffset, byteLength, byteStride, buffer; a buffer's
// byteLength; an animation sampler's input, output, interpolation; a channel's sampler, node, path; a
// skin's joints, inverseBindMatrices, skeleton; morph targets and weights; nodes' mesh, skin, weights) and
// sets it to a value chosen to break an arithmetic check (0, 1, -1, small counts, 2^8 ... 2^64-1, values
// that wrap a product or a sum against the actual view and buffer sizes, another valid index, a random
// one), deletes it, or duplicates, removes or swaps an entry of an array; now and then it rewires a new
// sampler and channel to random accessors and nodes, adds a sparse block, or overwrites one element of
// the binary data (key times out of order, NaN, joint and sparse indices out of range), keeping the buffers'
// sizes so that a mutated file gets past the readers before the one under test. Half of the mutations start
// from an input that reached the animation reader (reachedPool). Inputs that do not parse fall back to
// libFuzzer's own mutators (LLVMFuzzerMutate), and so does one mutation in 48 (on the JSON text or chunk).
#include "fuzz_support.h"
#include "io/gltf/gltf_import.h"
#include "io/gltf/gltf_schema.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

namespace easel::fuzz::gltf {

using nlohmann::json;
using Rng = std::mt19937_64;

// ---- The GLB container and data URIs ---------------------------------------------------------------

constexpr uint32_t kChunkJson = 0x4E4F534Au, kChunkBin = 0x004E4942u;

inline uint32_t readU32(const uint8_t* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}
inline void appendU32(std::string& s, uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    s.append(b, 4);
}

struct Glb {
    std::string json;
    std::string bin;
    bool hasBin = false;
};

// A GLB whose header and first chunk (JSON) are well formed, and its BIN chunk when the second chunk is one
// that fits; nullopt otherwise.
inline std::optional<Glb> splitGlb(const uint8_t* d, size_t n) {
    if (n < 20 || std::memcmp(d, "glTF", 4) != 0 || readU32(d + 4) != 2) return std::nullopt;
    const uint64_t length = std::min<uint64_t>(readU32(d + 8), n);
    const uint64_t jsonLength = readU32(d + 12);
    if (readU32(d + 16) != kChunkJson || 20 + jsonLength > length) return std::nullopt;
    Glb g;
    g.json.assign(reinterpret_cast<const char*>(d) + 20, jsonLength);
    const uint64_t at = 20 + jsonLength;
    if (at + 8 <= length) {
        const uint64_t binLength = readU32(d + at);
        if (readU32(d + at + 4) == kChunkBin && at + 8 + binLength <= length) {
            g.hasBin = true;
            g.bin.assign(reinterpret_cast<const char*>(d) + at + 8, binLength);
        }
    }
    return g;
}

// A GLB of a JSON chunk (padded with spaces) and, if given, a BIN chunk (padded with zeros).
inline std::string joinGlb(std::string jsonText, const std::string* bin) {
    while (jsonText.size() % 4) jsonText += ' ';
    std::string padded;
    if (bin) {
        padded = *bin;
        while (padded.size() % 4) padded += '\0';
    }
    const size_t total = 20 + jsonText.size() + (bin ? 8 + padded.size() : 0);
    std::string out = "glTF";
    appendU32(out, 2);
    appendU32(out, static_cast<uint32_t>(total));
    appendU32(out, static_cast<uint32_t>(jsonText.size()));
    appendU32(out, kChunkJson);
    out += jsonText;
    if (bin) {
        appendU32(out, static_cast<uint32_t>(padded.size()));
        appendU32(out, kChunkBin);
        out += padded;
    }
    return out;
}

inline std::string base64Encode(const std::string& in) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4);
    for (size_t i = 0; i < in.size(); i += 3) {
        uint32_t v = static_cast<uint8_t>(in[i]) << 16;
        if (i + 1 < in.size()) v |= static_cast<uint8_t>(in[i + 1]) << 8;
        if (i + 2 < in.size()) v |= static_cast<uint8_t>(in[i + 2]);
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < in.size() ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < in.size() ? digits[v & 63] : '=';
    }
    return out;
}

inline std::optional<std::string> base64Decode(std::string_view in) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::string out;
    uint32_t acc = 0;
    int bits = 0;
    for (char c : in) {
        if (c == '=') break;
        const int v = value(c);
        if (v < 0) return std::nullopt;
        acc = (acc << 6) | static_cast<uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out += static_cast<char>((acc >> bits) & 0xFF);
        }
    }
    return out;
}

inline const std::string kDataUriPrefix = "data:application/octet-stream;base64,";

// ---- Small helpers -----------------------------------------------------------------------------------

inline size_t below(Rng& r, size_t n) { // 0 .. n-1 (n > 0)
    return std::uniform_int_distribution<size_t>(0, n - 1)(r);
}
inline bool oneIn(Rng& r, size_t n) {
    return below(r, n) == 0;
}
template <class T> T anyOf(Rng& r, const std::vector<T>& v) {
    return v[below(r, v.size())];
}

inline const json& member(const json& obj, const char* key) {
    static const json null;
    if (!obj.is_object()) return null;
    auto it = obj.find(key);
    return it == obj.end() ? null : *it;
}
inline size_t arraySize(const json& j) {
    return j.is_array() ? j.size() : 0;
}
// A non-negative integer member, or `def`.
inline uint64_t u64(const json& obj, const char* key, uint64_t def = 0) {
    const json& v = member(obj, key);
    if (v.is_number_unsigned()) return v.get<uint64_t>();
    if (v.is_number_integer() && v.get<int64_t>() >= 0) return static_cast<uint64_t>(v.get<int64_t>());
    return def;
}

inline std::string escapeToken(const std::string& key) { // a JSON pointer token (RFC 6901)
    std::string out;
    for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return out;
}
inline std::string at(const std::string& base, size_t i) {
    return base + "/" + std::to_string(i);
}

inline size_t componentBytes(uint64_t componentType) {
    switch (componentType) {
    case 5120:
    case 5121:
        return 1;
    case 5122:
    case 5123:
        return 2;
    case 5125:
    case 5126:
        return 4;
    default:
        return 0;
    }
}
inline size_t componentsOf(const json& type) {
    if (!type.is_string()) return 0;
    const std::string& t = type.get_ref<const std::string&>();
    if (t == "SCALAR") return 1;
    if (t == "VEC2") return 2;
    if (t == "VEC3") return 3;
    if (t == "VEC4" || t == "MAT2") return 4;
    if (t == "MAT3") return 9;
    if (t == "MAT4") return 16;
    return 0;
}

// The bytes a buffer view covers according to the document (not checked against anything).
struct ViewInfo {
    uint64_t offset = 0, length = 0, stride = 0, bufferLength = 0;
    bool ok = false;
};
inline ViewInfo viewInfo(const json& doc, uint64_t view) {
    ViewInfo v;
    const json& views = member(doc, "bufferViews");
    if (view >= arraySize(views)) return v;
    const json& bv = views[view];
    v.offset = u64(bv, "byteOffset");
    v.length = u64(bv, "byteLength");
    v.stride = u64(bv, "byteStride");
    const json& buffers = member(doc, "buffers");
    const uint64_t b = u64(bv, "buffer", ~uint64_t(0));
    if (b < arraySize(buffers)) v.bufferLength = u64(buffers[b], "byteLength");
    v.ok = true;
    return v;
}

// ---- The document ------------------------------------------------------------------------------------

struct Doc {
    json j;
    bool glb = false;
    bool hasBin = false;
    std::string bin;                       // a GLB's BIN chunk (buffer 0 when it has no uri)
    std::map<size_t, std::string> uriData; // data-URI buffers decoded by a mutation, written back at the end
};

inline std::optional<Doc> parseDoc(const uint8_t* data, size_t size, bool glb) {
    Doc doc;
    doc.glb = glb;
    std::string text;
    if (glb) {
        auto g = splitGlb(data, size);
        if (!g) return std::nullopt;
        text = std::move(g->json);
        doc.hasBin = g->hasBin;
        doc.bin = std::move(g->bin);
    } else {
        text.assign(reinterpret_cast<const char*>(data), size);
    }
    if (easel::checkJsonDepth(text)) return std::nullopt; // dump() recurses: keep what the importer keeps
    doc.j = json::parse(text, nullptr, false);
    if (doc.j.is_discarded() || !doc.j.is_object()) return std::nullopt;
    return doc;
}

inline std::string serialise(Doc& doc) {
    for (auto& [i, bytes] : doc.uriData)
        if (doc.j["buffers"].is_array() && i < doc.j["buffers"].size() && doc.j["buffers"][i].is_object())
            doc.j["buffers"][i]["uri"] = kDataUriPrefix + base64Encode(bytes);
    doc.uriData.clear();
    const std::string text = doc.j.dump(-1, ' ', false, json::error_handler_t::replace);
    return doc.glb ? joinGlb(text, doc.hasBin ? &doc.bin : nullptr) : text;
}

// The bytes of buffer `i` as the importer would see them, when the mutator can edit them: a GLB's BIN
// chunk, or a data URI (decoded once, re-encoded by serialise); nullptr for files or anything malformed.
inline std::string* bufferBytes(Doc& doc, size_t i) {
    const json& buffers = member(doc.j, "buffers");
    if (i >= arraySize(buffers) || !buffers[i].is_object()) return nullptr;
    const json& b = buffers[i];
    if (!b.contains("uri")) return doc.glb && i == 0 && doc.hasBin ? &doc.bin : nullptr;
    if (auto it = doc.uriData.find(i); it != doc.uriData.end()) return &it->second;
    if (!b["uri"].is_string()) return nullptr;
    const std::string& uri = b["uri"].get_ref<const std::string&>();
    const size_t comma = uri.find(";base64,");
    if (uri.rfind("data:", 0) != 0 || comma == std::string::npos) return nullptr;
    auto bytes = base64Decode(std::string_view(uri).substr(comma + 8));
    if (!bytes) return nullptr;
    return &(doc.uriData[i] = std::move(*bytes));
}

// ---- Interesting values ------------------------------------------------------------------------------

constexpr uint64_t k2p(int n) {
    return uint64_t(1) << n;
}
constexpr uint64_t kU64Max = std::numeric_limits<uint64_t>::max();

// Boundaries of the integer types and the wrap points of 64-bit sums and products.
inline const std::vector<uint64_t>& boundaries() {
    static const std::vector<uint64_t> v = {
        0,           1,           2,           3,           4,           7,       8,
        12,          16,          255,         k2p(8),      k2p(8) + 1,  65535,   k2p(16),
        k2p(16) + 1, k2p(30),     k2p(31) - 1, k2p(31),     k2p(32) - 1, k2p(32), k2p(32) + 1,
        k2p(53),     k2p(53) + 1, k2p(62),     k2p(63) - 1, k2p(63),     kU64Max, kU64Max - 11,
        kU64Max - 3, kU64Max - 15};
    return v;
}

// A number the schema or the readers must refuse cleanly: negative, fractional, too large for 64 bits.
inline json oddNumber(Rng& r) {
    switch (below(r, 6)) {
    case 0:
        return -1;
    case 1:
        return std::numeric_limits<int64_t>::min();
    case 2:
        return 1.5;
    case 3:
        return 1e300;
    case 4:
        return 1.8446744073709552e19; // 2^64 as a double
    default:
        return -0.5;
    }
}

inline json boundary(Rng& r) {
    return anyOf(r, boundaries());
}

// `base` plus or minus a small amount, or a wrap of 2^64 around it.
inline uint64_t near(Rng& r, uint64_t base) {
    static const std::vector<uint64_t> deltas = {0, 1, 2, 3, 4, 8, 12, 16};
    const uint64_t d = anyOf(r, deltas);
    switch (below(r, 3)) {
    case 0:
        return base + d;
    case 1:
        return base - d; // may wrap below zero: 2^64 - d
    default:
        return kU64Max - base + 1 + d; // base + this wraps to d
    }
}

// ---- Slots: the fields a mutation may set or delete ---------------------------------------------------

enum class Kind {
    Ref,            // an index into the array `refs` points to
    Count,          // an accessor's or a sparse block's element count (`owner`: the accessor)
    AccessorOffset, // an accessor's (or a sparse part's) byteOffset (`owner`: the accessor)
    ViewOffset,     // a buffer view's byteOffset (`owner`: the view)
    ViewLength,     // a buffer view's byteLength (`owner`: the view)
    Stride,         // a buffer view's byteStride (`owner`: the view)
    BufferLength,   // a buffer's byteLength (`owner`: the buffer)
    ComponentType,
    SparseIndexType,
    AccessorType,
    Bool,
    Interpolation,
    Path,
    Weight, // a morph weight
};

struct Slot {
    std::string ptr;
    Kind kind;
    std::string refs; // for Ref: the JSON pointer of the array the index refers to
    size_t owner = 0;
    bool animation = false; // a field of an animation, or of an accessor or buffer view a sampler reads
};

// The accessors animation samplers read, and their buffer views (sparse ones included).
struct AnimationData {
    std::vector<bool> accessors, views;
};
inline AnimationData animationData(const json& doc) {
    AnimationData d;
    const json& accessors = member(doc, "accessors");
    d.accessors.assign(arraySize(accessors), false);
    d.views.assign(arraySize(member(doc, "bufferViews")), false);
    auto view = [&](const json& obj) {
        const uint64_t v = u64(obj, "bufferView", ~uint64_t(0));
        if (v < d.views.size()) d.views[v] = true;
    };
    const json& animations = member(doc, "animations");
    for (size_t a = 0; a < arraySize(animations); ++a) {
        const json& samplers = member(animations[a], "samplers");
        for (size_t i = 0; i < arraySize(samplers); ++i)
            for (const char* key : {"input", "output"}) {
                const uint64_t ai = u64(samplers[i], key, ~uint64_t(0));
                if (ai >= d.accessors.size()) continue;
                d.accessors[ai] = true;
                const json& acc = accessors[ai];
                view(acc);
                const json& sparse = member(acc, "sparse");
                view(member(sparse, "indices"));
                view(member(sparse, "values"));
            }
    }
    return d;
}

inline std::vector<Slot> collectSlots(const json& doc) {
    std::vector<Slot> s;
    const AnimationData anim = animationData(doc);
    bool animation = false; // whether the slots added now are animation data
    auto add = [&](std::string ptr, Kind k, std::string refs = {}, size_t owner = 0) {
        s.push_back({std::move(ptr), k, std::move(refs), owner, animation});
    };
    const json& accessors = member(doc, "accessors");
    for (size_t i = 0; i < arraySize(accessors); ++i) {
        const json& a = accessors[i];
        if (!a.is_object()) continue;
        animation = anim.accessors[i];
        const std::string p = at("/accessors", i);
        add(p + "/bufferView", Kind::Ref, "/bufferViews");
        add(p + "/byteOffset", Kind::AccessorOffset, {}, i);
        add(p + "/componentType", Kind::ComponentType);
        add(p + "/count", Kind::Count, {}, i);
        add(p + "/type", Kind::AccessorType);
        // normalized: the schema refuses it on FLOAT and UNSIGNED_INT (mutated rarely there).
        const uint64_t ct = u64(a, "componentType");
        if ((ct >= 5120 && ct <= 5123) || a.contains("normalized") || s.size() % 8 == 0)
            add(p + "/normalized", Kind::Bool);
        const json& sparse = member(a, "sparse");
        if (!sparse.is_object()) continue;
        add(p + "/sparse/count", Kind::Count, {}, i);
        for (const char* part : {"indices", "values"}) {
            if (!member(sparse, part).is_object()) continue;
            const std::string sp = p + "/sparse/" + part;
            add(sp + "/bufferView", Kind::Ref, "/bufferViews");
            add(sp + "/byteOffset", Kind::AccessorOffset, {}, i);
            if (std::strcmp(part, "indices") == 0) add(sp + "/componentType", Kind::SparseIndexType);
        }
    }
    const json& views = member(doc, "bufferViews");
    for (size_t i = 0; i < arraySize(views); ++i) {
        if (!views[i].is_object()) continue;
        animation = anim.views[i];
        const std::string p = at("/bufferViews", i);
        add(p + "/buffer", Kind::Ref, "/buffers");
        add(p + "/byteOffset", Kind::ViewOffset, {}, i);
        add(p + "/byteLength", Kind::ViewLength, {}, i);
        add(p + "/byteStride", Kind::Stride, {}, i);
    }
    animation = false;
    const json& buffers = member(doc, "buffers");
    for (size_t i = 0; i < arraySize(buffers); ++i)
        if (buffers[i].is_object()) add(at("/buffers", i) + "/byteLength", Kind::BufferLength, {}, i);
    animation = true;
    const json& animations = member(doc, "animations");
    for (size_t a = 0; a < arraySize(animations); ++a) {
        const std::string p = at("/animations", a);
        const json& samplers = member(animations[a], "samplers");
        for (size_t i = 0; i < arraySize(samplers); ++i) {
            if (!samplers[i].is_object()) continue;
            const std::string sp = at(p + "/samplers", i);
            add(sp + "/input", Kind::Ref, "/accessors");
            add(sp + "/output", Kind::Ref, "/accessors");
            add(sp + "/interpolation", Kind::Interpolation);
        }
        const json& channels = member(animations[a], "channels");
        for (size_t i = 0; i < arraySize(channels); ++i) {
            if (!channels[i].is_object()) continue;
            const std::string cp = at(p + "/channels", i);
            add(cp + "/sampler", Kind::Ref, p + "/samplers");
            if (!member(channels[i], "target").is_object()) continue;
            add(cp + "/target/node", Kind::Ref, "/nodes");
            add(cp + "/target/path", Kind::Path);
        }
    }
    animation = false;
    const json& skins = member(doc, "skins");
    for (size_t k = 0; k < arraySize(skins); ++k) {
        if (!skins[k].is_object()) continue;
        const std::string p = at("/skins", k);
        const json& joints = member(skins[k], "joints");
        for (size_t j = 0; j < arraySize(joints); ++j) add(at(p + "/joints", j), Kind::Ref, "/nodes");
        add(p + "/inverseBindMatrices", Kind::Ref, "/accessors");
        add(p + "/skeleton", Kind::Ref, "/nodes");
    }
    const json& meshes = member(doc, "meshes");
    for (size_t m = 0; m < arraySize(meshes); ++m) {
        const std::string p = at("/meshes", m);
        const json& weights = member(meshes[m], "weights");
        for (size_t w = 0; w < arraySize(weights); ++w) add(at(p + "/weights", w), Kind::Weight);
        const json& prims = member(meshes[m], "primitives");
        for (size_t k = 0; k < arraySize(prims); ++k) {
            if (!prims[k].is_object()) continue;
            const std::string pp = at(p + "/primitives", k);
            add(pp + "/indices", Kind::Ref, "/accessors");
            if (const json& attrs = member(prims[k], "attributes"); attrs.is_object()) {
                for (auto it = attrs.begin(); it != attrs.end(); ++it)
                    add(pp + "/attributes/" + escapeToken(it.key()), Kind::Ref, "/accessors");
                for (const char* name : {"JOINTS_0", "WEIGHTS_0"})
                    if (!attrs.contains(name)) add(pp + "/attributes/" + name, Kind::Ref, "/accessors");
            }
            const json& targets = member(prims[k], "targets");
            for (size_t t = 0; t < arraySize(targets); ++t) {
                if (!targets[t].is_object()) continue;
                const std::string tp = at(pp + "/targets", t);
                for (const char* name : {"POSITION", "NORMAL"}) add(tp + "/" + name, Kind::Ref, "/accessors");
            }
        }
    }
    const json& nodes = member(doc, "nodes");
    for (size_t n = 0; n < arraySize(nodes); ++n) {
        if (!nodes[n].is_object()) continue;
        const std::string p = at("/nodes", n);
        add(p + "/mesh", Kind::Ref, "/meshes");
        add(p + "/skin", Kind::Ref, "/skins");
        const json& weights = member(nodes[n], "weights");
        for (size_t w = 0; w < arraySize(weights); ++w) add(at(p + "/weights", w), Kind::Weight);
    }
    return s;
}

// A slot: half of the time (when the document has animations) one of the animation data's, so that most
// mutations leave the meshes, skins and nodes before it readable.
inline const Slot* pickSlot(const std::vector<Slot>& slots, Rng& r) {
    if (slots.empty()) return nullptr;
    if (oneIn(r, 2)) {
        std::vector<size_t> anim;
        for (size_t i = 0; i < slots.size(); ++i)
            if (slots[i].animation) anim.push_back(i);
        if (!anim.empty()) return &slots[anim[below(r, anim.size())]];
    }
    return &slots[below(r, slots.size())];
}

// The accessor's element size in bytes (1 when its type or component type is unknown).
inline uint64_t elementBytes(const json& doc, size_t accessor) {
    const json& a = member(doc, "accessors")[accessor];
    const uint64_t e = componentBytes(u64(a, "componentType")) * componentsOf(member(a, "type"));
    return e ? e : 1;
}

// A value for `slot`, chosen to stress the check that guards it.
inline json valueFor(const Slot& slot, const json& doc, Rng& r) {
    const json& current =
        doc.contains(json::json_pointer(slot.ptr)) ? doc.at(json::json_pointer(slot.ptr)) : json();
    const uint64_t cur = current.is_number_unsigned()  ? current.get<uint64_t>()
                         : current.is_number_integer() ? static_cast<uint64_t>(current.get<int64_t>())
                                                       : 0;
    if (oneIn(r, 16)) return oddNumber(r);
    switch (slot.kind) {
    case Kind::Ref: {
        const size_t n = arraySize(
            doc.contains(json::json_pointer(slot.refs)) ? doc.at(json::json_pointer(slot.refs)) : json());
        switch (below(r, 20)) {
        case 0:
        case 1:
            return n; // one past the end
        case 2:
            return n + 1;
        case 3:
            return -1;
        case 4:
            return anyOf(r, std::vector<uint64_t>{k2p(31) - 1, k2p(31), k2p(32), k2p(32) + 1, kU64Max});
        default:
            return n ? below(r, n) : 0; // another valid index (mostly)
        }
    }
    case Kind::Count: {
        const json& a = member(doc, "accessors")[slot.owner];
        const uint64_t e = elementBytes(doc, slot.owner);
        const ViewInfo v = viewInfo(doc, u64(a, "bufferView", kU64Max));
        const uint64_t fit = v.ok ? (v.length > u64(a, "byteOffset") ? v.length - u64(a, "byteOffset") : 0) /
                                        (v.stride ? v.stride : e)
                                  : 0;
        switch (below(r, 10)) {
        case 0:
            return cur + 1;
        case 1:
            return cur ? cur - 1 : 0;
        case 2:
            return cur * anyOf(r, std::vector<uint64_t>{2, 3, 4});
        case 3:
            return std::max<uint64_t>(cur / 3, 1);
        case 4:
            return fit + below(r, 2); // what the view holds, and one more
        case 5:
            return kU64Max / e + 1 + below(r, 4); // count * element size wraps to a small number
        case 6:
            return k2p(32) / e + below(r, 2); // ... in 32 bits
        case 7:
            return k2p(30);
        default:
            return boundary(r);
        }
    }
    case Kind::AccessorOffset: {
        const json& a = member(doc, "accessors")[slot.owner];
        const uint64_t e = elementBytes(doc, slot.owner);
        const ViewInfo v = viewInfo(doc, u64(a, "bufferView", kU64Max));
        switch (below(r, 6)) {
        case 0:
            return near(r, cur);
        case 1:
            return near(r, v.length);
        case 2:
            return v.length >= e ? near(r, v.length - e) : 0;
        case 3:
            return near(r, k2p(63));
        default:
            return boundary(r);
        }
    }
    case Kind::ViewOffset:
    case Kind::ViewLength: {
        const ViewInfo v = viewInfo(doc, slot.owner);
        const uint64_t other = slot.kind == Kind::ViewOffset ? v.length : v.offset;
        switch (below(r, 7)) {
        case 0:
            return near(r, cur);
        case 1:
            return near(r, v.bufferLength);
        case 2:
            return v.bufferLength >= other ? near(r, v.bufferLength - other) : 0; // just fits, or just not
        case 3:
            return kU64Max - other + 1 + below(r, 8); // offset + length wraps below the buffer
        case 4:
            return near(r, k2p(63));
        default:
            return boundary(r);
        }
    }
    case Kind::Stride: {
        static const std::vector<uint64_t> strides = {4, 8, 12, 16, 20, 24, 32, 48, 64, 128, 252, 256};
        if (oneIn(r, 8)) return boundary(r);
        return anyOf(r, strides);
    }
    case Kind::BufferLength: {
        if (oneIn(r, 3)) return boundary(r);
        return near(r, cur);
    }
    case Kind::ComponentType:
        return anyOf(r, std::vector<uint64_t>{5120, 5121, 5122, 5123, 5125, 5126, 5124, 0});
    case Kind::SparseIndexType:
        return anyOf(r, std::vector<uint64_t>{5121, 5123, 5125, 5126, 5120});
    case Kind::AccessorType:
        return anyOf(
            r, std::vector<std::string>{"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4", "VEC5"});
    case Kind::Bool:
        return oneIn(r, 8) ? json(1) : json(!current.is_boolean() || !current.get<bool>());
    case Kind::Interpolation:
        return anyOf(r, std::vector<std::string>{"STEP", "LINEAR", "CUBICSPLINE", "STEP", "LINEAR",
                                                 "CUBICSPLINE", "", "SLERP"});
    case Kind::Path:
        return anyOf(r, std::vector<std::string>{"translation", "rotation", "scale", "weights", "translation",
                                                 "rotation", "scale", "weights", "pointer"});
    case Kind::Weight:
        return anyOf(r, std::vector<double>{0.0, 1.0, -1.0, 0.5, 2.0, 1e30, 3.4e38, 3.5e38, 1e-45});
    }
    return 0;
}

// ---- Mutations ---------------------------------------------------------------------------------------

// The arrays whose entries a mutation duplicates, removes or swaps.
inline std::vector<std::string> entryArrays(const json& doc) {
    std::vector<std::string> out;
    for (const char* key : {"accessors", "bufferViews", "buffers", "animations", "skins", "nodes", "meshes"})
        if (arraySize(member(doc, key))) out.push_back(std::string("/") + key);
    const json& animations = member(doc, "animations");
    for (size_t a = 0; a < arraySize(animations); ++a)
        for (const char* key : {"samplers", "channels"})
            if (arraySize(member(animations[a], key))) out.push_back(at("/animations", a) + "/" + key);
    const json& skins = member(doc, "skins");
    for (size_t k = 0; k < arraySize(skins); ++k)
        if (arraySize(member(skins[k], "joints"))) out.push_back(at("/skins", k) + "/joints");
    const json& meshes = member(doc, "meshes");
    for (size_t m = 0; m < arraySize(meshes); ++m) {
        const std::string p = at("/meshes", m);
        if (arraySize(member(meshes[m], "weights"))) out.push_back(p + "/weights");
        const json& prims = member(meshes[m], "primitives");
        if (arraySize(prims)) out.push_back(p + "/primitives");
        for (size_t k = 0; k < arraySize(prims); ++k)
            if (arraySize(member(prims[k], "targets"))) out.push_back(at(p + "/primitives", k) + "/targets");
    }
    const json& nodes = member(doc, "nodes");
    for (size_t n = 0; n < arraySize(nodes); ++n)
        for (const char* key : {"weights", "children"})
            if (arraySize(member(nodes[n], key))) out.push_back(at("/nodes", n) + "/" + key);
    return out;
}

inline void eraseAt(json& doc, const json::json_pointer& p) {
    json& parent = doc.at(p.parent_pointer());
    if (parent.is_object())
        parent.erase(p.back());
    else if (parent.is_array())
        parent.erase(static_cast<size_t>(std::stoul(p.back())));
}

inline bool mutateEntries(json& doc, Rng& r) {
    const auto arrays = entryArrays(doc);
    if (arrays.empty()) return false;
    json& arr = doc.at(json::json_pointer(anyOf(r, arrays)));
    const size_t n = arr.size(), i = below(r, n);
    switch (below(r, 4)) {
    case 0: // remove one: every later index now names the next entry
        arr.erase(i);
        return true;
    case 1: { // swap two
        std::swap(arr[i], arr[below(r, n)]);
        return true;
    }
    case 2: { // insert a copy before an entry
        json copy = arr[i];
        arr.insert(arr.begin() + static_cast<std::ptrdiff_t>(below(r, n + 1)), std::move(copy));
        return true;
    }
    default: { // append a copy (indices stay valid)
        json copy = arr[i];
        arr.push_back(std::move(copy));
        return true;
    }
    }
}

// A new sampler over random accessors and a channel that drives a random node with it.
inline bool addAnimation(json& doc, Rng& r) {
    const size_t accessors = arraySize(member(doc, "accessors")), nodes = arraySize(member(doc, "nodes"));
    if (!accessors || !nodes) return false;
    if (!member(doc, "animations").is_array() || doc["animations"].empty() || oneIn(r, 4))
        doc["animations"].push_back({{"samplers", json::array()}, {"channels", json::array()}});
    json& a = doc["animations"][below(r, doc["animations"].size())];
    if (!a.is_object()) return false;
    if (!a["samplers"].is_array()) a["samplers"] = json::array();
    if (!a["channels"].is_array()) a["channels"] = json::array();
    const std::vector<std::string> interps = {"STEP", "LINEAR", "CUBICSPLINE"};
    const std::vector<std::string> paths = {"translation", "rotation", "scale", "weights"};
    a["samplers"].push_back({{"input", below(r, accessors)},
                             {"output", below(r, accessors)},
                             {"interpolation", anyOf(r, interps)}});
    a["channels"].push_back({{"sampler", a["samplers"].size() - 1},
                             {"target", {{"node", below(r, nodes)}, {"path", anyOf(r, paths)}}}});
    return true;
}

// A sparse block on a random accessor, its indices and values in random views.
inline bool addSparse(json& doc, Rng& r) {
    const size_t accessors = arraySize(member(doc, "accessors")),
                 views = arraySize(member(doc, "bufferViews"));
    if (!accessors || !views) return false;
    json& a = doc["accessors"][below(r, accessors)];
    if (!a.is_object()) return false;
    const uint64_t count = std::max<uint64_t>(u64(a, "count", 1), 1);
    a["sparse"] = {{"count", 1 + below(r, static_cast<size_t>(std::min<uint64_t>(count, 4)))},
                   {"indices",
                    {{"bufferView", below(r, views)},
                     {"byteOffset", 4 * below(r, 4)},
                     {"componentType", anyOf(r, std::vector<int>{5121, 5123, 5125})}}},
                   {"values", {{"bufferView", below(r, views)}, {"byteOffset", 4 * below(r, 4)}}}};
    if (oneIn(r, 2)) a.erase("bufferView"); // zeros with substitutions
    return true;
}

// Morph weights on a mesh or a node: as many as there are targets, one more or one fewer.
inline bool setWeights(json& doc, Rng& r) {
    const char* key = oneIn(r, 2) ? "meshes" : "nodes";
    const size_t n = arraySize(member(doc, key));
    if (!n) return false;
    json& o = doc[key][below(r, n)];
    if (!o.is_object()) return false;
    if (oneIn(r, 4)) return o.erase("weights"), true;
    json w = json::array();
    const size_t count = below(r, 4);
    for (size_t i = 0; i < count; ++i) w.push_back(anyOf(r, std::vector<double>{0.0, 0.25, 1.0, -1.0}));
    o["weights"] = std::move(w);
    return true;
}

// A matrix on a node (animated nodes must use TRS), or its removal.
inline bool toggleMatrix(json& doc, Rng& r) {
    const size_t n = arraySize(member(doc, "nodes"));
    if (!n) return false;
    json& node = doc["nodes"][below(r, n)];
    if (!node.is_object()) return false;
    if (node.contains("matrix")) return node.erase("matrix"), true;
    node["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    return true;
}

// Overwrites one component of one element of an accessor's data (or of its sparse indices), or a random
// word of a buffer, with a value the readers must check: NaN, Inf, a copy of the previous element (key
// times that do not increase), an integer at a type's limit or at the count.
inline bool mutateData(Doc& doc, Rng& r) {
    const json& accessors = member(doc.j, "accessors");
    const size_t buffers = arraySize(member(doc.j, "buffers"));
    if (!buffers) return false;
    if (!arraySize(accessors) || oneIn(r, 4)) { // a random aligned word of a random buffer
        std::string* bytes = bufferBytes(doc, below(r, buffers));
        if (!bytes || bytes->size() < 4) return false;
        const size_t pos = 4 * below(r, bytes->size() / 4);
        const uint32_t v = static_cast<uint32_t>(anyOf(
            r, std::vector<uint64_t>{0, 1, 0xFF, 0xFFFF, 0x7FC00000, 0x7F800000, 0xFFFFFFFF, 0x80000000}));
        std::memcpy(bytes->data() + pos, &v, 4);
        return true;
    }
    const size_t ai = below(r, accessors.size());
    const json& a = accessors[ai];
    const json& sparse = member(a, "sparse");
    const bool sparseIndices = sparse.is_object() && member(sparse, "indices").is_object() && oneIn(r, 3);
    const json& src = sparseIndices ? sparse["indices"] : a;
    const ViewInfo v = viewInfo(doc.j, u64(src, "bufferView", kU64Max));
    if (!v.ok) return false;
    const json& bv = doc.j["bufferViews"][u64(src, "bufferView")];
    std::string* bytes = bufferBytes(doc, u64(bv, "buffer", kU64Max));
    if (!bytes) return false;
    const uint64_t ctype = u64(src, "componentType");
    const uint64_t csize = componentBytes(ctype);
    const uint64_t comps = sparseIndices ? 1 : componentsOf(member(a, "type"));
    const uint64_t count = sparseIndices ? u64(sparse, "count") : u64(a, "count");
    if (!csize || !comps || !count) return false;
    const uint64_t stride = sparseIndices || !v.stride ? csize * comps : v.stride;
    const uint64_t k = below(r, static_cast<size_t>(std::min<uint64_t>(count, 1u << 16)));
    const uint64_t c = below(r, static_cast<size_t>(comps));
    uint64_t pos = 0, step = 0; // offset + byteOffset + k * stride + c * csize, unless that wraps
    if (__builtin_mul_overflow(k, stride, &step) ||
        __builtin_add_overflow(v.offset, u64(src, "byteOffset"), &pos) ||
        __builtin_add_overflow(pos, step, &pos) || __builtin_add_overflow(pos, c * csize, &pos))
        return false;
    if (pos > bytes->size() || csize > bytes->size() - pos) return false;
    char* p = bytes->data() + pos;
    const bool hasPrev = k > 0 && stride <= pos; // the previous element lies in the buffer too
    if (ctype == 5126) {
        float prev = 0.0f; // the previous element's value: key times that do not increase
        if (hasPrev) std::memcpy(&prev, p - stride, 4);
        const float f = anyOf(r, std::vector<float>{std::numeric_limits<float>::quiet_NaN(),
                                                    std::numeric_limits<float>::infinity(),
                                                    -std::numeric_limits<float>::infinity(), prev,
                                                    prev - 1.0f, 0.0f, -0.0f, 1.0f, -1.0f, 3.4e38f, 1e-45f});
        std::memcpy(p, &f, 4);
    } else {
        const uint64_t top = csize == 1 ? 0xFF : csize == 2 ? 0xFFFF : 0xFFFFFFFF;
        uint64_t value =
            anyOf(r, std::vector<uint64_t>{0, 1, 2, 4, top, top - 1, top / 2 + 1, count, count - 1});
        if (hasPrev && oneIn(r, 3)) { // the previous element's value: sparse indices that do not increase
            value = 0;
            std::memcpy(&value, p - stride, csize);
        }
        std::memcpy(p, &value, csize);
    }
    return true;
}

// One structural mutation of the document; false when none applied.
inline bool mutateOnce(Doc& doc, Rng& r) {
    const size_t choice = below(r, 100);
    if (choice < 52) { // set a field
        const auto slots = collectSlots(doc.j);
        const Slot* s = pickSlot(slots, r);
        if (!s) return false;
        doc.j[json::json_pointer(s->ptr)] = valueFor(*s, doc.j, r);
        return true;
    }
    if (choice < 60) { // delete a field
        const auto slots = collectSlots(doc.j);
        const Slot* s = pickSlot(slots, r);
        if (!s) return false;
        const json::json_pointer p(s->ptr);
        if (!doc.j.contains(p)) return false;
        eraseAt(doc.j, p);
        return true;
    }
    if (choice < 76) return mutateEntries(doc.j, r);
    if (choice < 82) return addAnimation(doc.j, r);
    if (choice < 85) return addSparse(doc.j, r);
    if (choice < 88) return setWeights(doc.j, r);
    if (choice < 90) return toggleMatrix(doc.j, r);
    return mutateData(doc, r);
}

// libFuzzer's own mutators on the document's text; in a GLB, on the JSON chunk only (the container and
// the BIN chunk are rebuilt around it).
inline size_t byteMutateText(Doc& doc, uint8_t* data, size_t maxSize) {
    std::string text = doc.j.dump(-1, ' ', false, json::error_handler_t::replace);
    const size_t room = std::max(maxSize, text.size()) + 64;
    std::vector<uint8_t> buf(room);
    std::memcpy(buf.data(), text.data(), text.size());
    const size_t n = LLVMFuzzerMutate(buf.data(), text.size(), room);
    text.assign(reinterpret_cast<const char*>(buf.data()), n);
    const std::string out = doc.glb ? joinGlb(text, doc.hasBin ? &doc.bin : nullptr) : text;
    if (out.size() > maxSize) return 0;
    std::memcpy(data, out.data(), out.size());
    return out.size();
}

// Inputs that reached the animation reader (loaded with animations, or refused in one): libFuzzer's corpus
// grows mostly with inputs refused earlier (each new refusal of a mesh or schema field is new coverage),
// and their offspring rarely get past the same refusal, so half of the mutations start from one of these
// instead. At most kPoolSize, the newest replacing a random one.
constexpr size_t kPoolSize = 256;
inline std::vector<std::string>& reachedPool() {
    static auto* pool = new std::vector<std::string>;
    return *pool;
}
inline void rememberReached(const uint8_t* data, size_t size) {
    static Rng replace(1);
    auto& pool = reachedPool();
    std::string input(reinterpret_cast<const char*>(data), size);
    if (pool.size() < kPoolSize)
        pool.push_back(std::move(input));
    else
        pool[below(replace, kPoolSize)] = std::move(input);
}

// LLVMFuzzerCustomMutator for a .gltf (glb false) or a .glb harness.
inline size_t mutate(uint8_t* data, size_t size, size_t maxSize, unsigned int seed, bool glb) {
    Rng r(seed);
    if (const auto& pool = reachedPool(); !pool.empty() && oneIn(r, 2)) {
        const std::string& parent = pool[below(r, pool.size())];
        if (parent.size() <= maxSize) {
            std::memcpy(data, parent.data(), parent.size());
            size = parent.size();
        }
    }
    auto doc = parseDoc(data, size, glb);
    if (!doc) return LLVMFuzzerMutate(data, size, maxSize);
    try {
        if (oneIn(r, 48))
            if (const size_t n = byteMutateText(*doc, data, maxSize)) return n;
        // Mostly one change: libFuzzer stacks up to -mutate_depth (5) mutations on an input before it
        // takes a fresh one, and a file with many broken fields is refused at the first.
        const size_t rounds = oneIn(r, 4) ? 2 + below(r, 3) : 1;
        bool changed = false;
        for (size_t i = 0; i < rounds; ++i) changed |= mutateOnce(*doc, r);
        if (!changed) return LLVMFuzzerMutate(data, size, maxSize);
        const std::string out = serialise(*doc);
        if (out.size() > maxSize) return LLVMFuzzerMutate(data, size, maxSize);
        std::memcpy(data, out.data(), out.size());
        return out.size();
    } catch (const std::exception&) { // a json_pointer into a mistyped document, a stoul of a bad token
        return LLVMFuzzerMutate(data, size, maxSize);
    }
}

// LLVMFuzzerCustomCrossOver: mostly the mutator on the first document; else the first document with one
// element of the second's animations, skins, accessors, buffer views, nodes or meshes, appended or in place
// of one of its own (the first document's buffers are kept).
inline size_t crossOver(const uint8_t* data1, size_t size1, const uint8_t* data2, size_t size2, uint8_t* out,
                        size_t maxOutSize, unsigned int seed, bool glb) {
    Rng r(seed);
    // libFuzzer picks the cross-over as often as the mutator: three times in four, mutate the first.
    if (!oneIn(r, 4)) {
        if (size1 > maxOutSize) return 0;
        std::memcpy(out, data1, size1);
        return mutate(out, size1, maxOutSize, static_cast<unsigned>(r()), glb);
    }
    auto a = parseDoc(data1, size1, glb), b = parseDoc(data2, size2, glb);
    if (!a || !b) return 0;
    try {
        static const std::vector<const char*> keys = {"animations", "animations",  "animations", "skins",
                                                      "accessors",  "bufferViews", "nodes",      "meshes"};
        const char* key = anyOf(r, keys);
        const json& from = member(b->j, key);
        if (!arraySize(from)) return 0;
        const json& item = from[below(r, from.size())];
        json& to = a->j[key];
        if (!to.is_array()) to = json::array();
        if (to.empty() || oneIn(r, 2))
            to.push_back(item);
        else
            to[below(r, to.size())] = item;
        const std::string text = serialise(*a);
        if (text.size() > maxOutSize) return 0;
        std::memcpy(out, text.data(), text.size());
        return text.size();
    } catch (const std::exception&) {
        return 0;
    }
}

// ---- The run: import, and count what reached the animation reader --------------------------------------

struct RunStats {
    uint64_t executions = 0;
    uint64_t reached = 0; // imports that reached importAnimations (see importCounted)
    double slowest = 0.0; // seconds, the slowest import
};
inline RunStats& runStats() { // never freed: the exit handler reads it after static destructors ran
    static RunStats* s = new RunStats;
    return *s;
}

// The figures, at exit: on stderr (libFuzzer's log) and in the file EASEL_FUZZ_REACHED_FILE names, if set.
// bootstrap.sh fuzz reads the "reached" line from the log into the ledger.
inline void reportAtExit() {
    std::atexit([] {
        const RunStats& s = runStats();
        char line[256];
        std::snprintf(line, sizeof line,
                      "easel fuzz: reached the animation reader in %llu of %llu executions\n"
                      "easel fuzz: slowest execution %.3f s\n",
                      static_cast<unsigned long long>(s.reached),
                      static_cast<unsigned long long>(s.executions), s.slowest);
        std::fputs(line, stderr);
        if (const char* file = std::getenv("EASEL_FUZZ_REACHED_FILE"))
            if (FILE* f = std::fopen(file, "w")) {
                std::fputs(line, f);
                std::fclose(f);
            }
    });
}

// importGltf on `path` (only std::runtime_error is a clean refusal). A run reached the animation reader
// when the scene has animations or the refusal names a JSON pointer under /animations/ (the importer names
// what it refuses; schema refusals of animation fields count too, they are the reader's first checks).
// An input that reached the animation reader joins the pool of parents the mutator starts from half of
// the time (reachedPool).
// EASEL_FUZZ_VERBOSE=1 prints each outcome (to check seeds: ./fuzz_gltf_struct FILE...).
inline void importCounted(const std::string& path, const uint8_t* data, size_t size) {
    static const bool verbose = std::getenv("EASEL_FUZZ_VERBOSE") != nullptr;
    RunStats& s = runStats();
    ++s.executions;
    bool reached = false;
    const auto start = std::chrono::steady_clock::now();
    expectCleanRefusal([&] {
        try {
            const Scene scene = easel::importGltf(path);
            reached = !scene.animations.empty();
            if (verbose) {
                std::fprintf(
                    stderr, "easel fuzz: loaded: %zu nodes, %zu skins, %zu animations, %zu warnings\n",
                    scene.nodes.size(), scene.skins.size(), scene.animations.size(), scene.warnings.size());
                for (const std::string& w : scene.warnings)
                    std::fprintf(stderr, "easel fuzz: warning: %s\n", w.c_str());
            }
        } catch (const std::runtime_error& e) {
            reached = std::strstr(e.what(), "/animations/") != nullptr;
            if (verbose) std::fprintf(stderr, "easel fuzz: refused: %s\n", e.what());
            throw;
        }
    });
    s.slowest =
        std::max(s.slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (reached) {
        ++s.reached;
        rememberReached(data, size);
    }
}

} // namespace easel::fuzz::gltf
