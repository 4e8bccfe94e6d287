#include "io/gltf/gltf_container.h"

#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_extensions.h"
#include "io/gltf/gltf_import.h" // kEaselExtension
#include "scene/message.h"

#include <cstring>
#include <set>

namespace easel::gltfread {

using nlohmann::json;

namespace {

uint32_t readU32(const unsigned char* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

void checkCount(const json& doc, const char* key, size_t limit) {
    auto it = doc.find(key);
    if (it == doc.end() || !it->is_array() || it->size() <= limit) return;
    fail(std::string("/") + key + ": " + std::to_string(it->size()) + " elements, more than the " +
         std::to_string(limit) + " a scene may have");
}

// `doc[key][i][nested]` of every element i.
void checkNestedCounts(const json& doc, const char* key, const char* nested) {
    auto it = doc.find(key);
    if (it == doc.end() || !it->is_array()) return;
    for (size_t i = 0; i < it->size(); ++i) {
        const json& e = (*it)[i];
        if (!e.is_object()) continue;
        auto n = e.find(nested);
        if (n != e.end() && n->is_array() && n->size() > kMaxNestedElements)
            fail(indexed(key, i) + "/" + nested + ": " + std::to_string(n->size()) +
                 " elements, more than the " + std::to_string(kMaxNestedElements) + " allowed");
    }
}

} // namespace

std::string firstLine(const std::string& text) {
    std::string s = text;
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    auto nl = s.find('\n');
    if (nl != std::string::npos) s = s.substr(0, nl);
    return boundedLine(s);
}

// The JSON chunk of a GLB container and the size of its BIN chunk, after checking the header and the
// chunk headers against the file's size (all sums in 64 bits).
GlbChunks glbChunks(const std::vector<unsigned char>& bytes) {
    const uint64_t size = bytes.size();
    if (size < 20) fail("truncated GLB (" + std::to_string(size) + " bytes, shorter than its header)");
    const uint32_t version = readU32(&bytes[4]);
    const uint64_t length = readU32(&bytes[8]);
    if (version != 2) fail("GLB container version " + std::to_string(version) + " is not supported (only 2)");
    if (length > size)
        fail("truncated GLB: header says " + std::to_string(length) + " bytes, the file has " +
             std::to_string(size));
    if (length < 20) fail("GLB header: length " + std::to_string(length) + " is shorter than the header");
    const uint64_t chunkLength = readU32(&bytes[12]), chunkType = readU32(&bytes[16]);
    if (chunkType != 0x4E4F534Au) fail("GLB: the first chunk is not JSON");
    if (chunkLength == 0) fail("GLB: the JSON chunk is empty");
    if (chunkLength + 20 > length) fail("truncated GLB: the JSON chunk runs past the end");
    GlbChunks out;
    out.json.assign(reinterpret_cast<const char*>(&bytes[20]), static_cast<size_t>(chunkLength));
    const uint64_t next = 20 + chunkLength;
    if (next == length) return out;
    if (next + 8 > length) fail("truncated GLB: the second chunk's header runs past the end");
    const uint64_t binLength = readU32(&bytes[next]), binType = readU32(&bytes[next + 4]);
    if (binType != 0x004E4942u) fail("GLB: the second chunk is not BIN");
    if (next + 8 + binLength > length)
        fail("truncated GLB: the BIN chunk (" + std::to_string(binLength) + " bytes) runs past the end");
    out.binSize = binLength;
    return out;
}

std::vector<unsigned char> replaceGlbJson(const std::vector<unsigned char>& bytes, const std::string& text) {
    const uint64_t length = readU32(&bytes[8]), oldJson = readU32(&bytes[12]);
    std::string padded = text;
    while (padded.size() % 4) padded.push_back(' ');
    const uint64_t rest = length - 20 - oldJson; // the BIN chunk with its header, or nothing
    const uint64_t total = 20 + padded.size() + rest;
    if (total > 0xFFFFFFFFull) fail("GLB: the file is too large to read (over 4 GiB)");
    std::vector<unsigned char> out(static_cast<size_t>(total));
    auto u32 = [&](size_t at, uint64_t v) {
        const uint32_t w = static_cast<uint32_t>(v);
        std::memcpy(&out[at], &w, 4);
    };
    std::memcpy(out.data(), bytes.data(), 8); // magic, version
    u32(8, total);
    u32(12, padded.size());
    u32(16, 0x4E4F534Au);
    std::memcpy(&out[20], padded.data(), padded.size());
    if (rest)
        std::memcpy(&out[20 + padded.size()], &bytes[static_cast<size_t>(20 + oldJson)],
                    static_cast<size_t>(rest));
    return out;
}

// A loader must refuse a file whose required extensions it does not implement (meshopt, for example).
// Draco is decoded (gltf_draco.h); PBR shading extensions are kept unread (gltf_extensions.h).
void checkExtensionsRequired(const json& doc) {
    static const std::set<std::string> supported = {"KHR_texture_transform", "KHR_lights_punctual",
                                                    "KHR_materials_emissive_strength",
                                                    "KHR_draco_mesh_compression", kEaselExtension};
    auto it = doc.find("extensionsRequired");
    if (it == doc.end()) return;
    for (const auto& e : *it)
        if (!supported.count(e.get<std::string>()) && !gltfext::acceptedWhenRequired(e.get<std::string>()))
            fail("/extensionsRequired: requires the unsupported extension " +
                 quoteExcerpt(e.get<std::string>()));
}

void checkGltfCounts(const json& doc) {
    checkCount(doc, "nodes", kMaxNodes);
    for (const char* key : {"meshes", "materials", "textures", "images", "samplers", "cameras", "skins",
                            "animations", "accessors", "bufferViews", "buffers", "scenes"})
        checkCount(doc, key, kMaxArrayElements);
    checkNestedCounts(doc, "meshes", "primitives");
    checkNestedCounts(doc, "animations", "channels");
    checkNestedCounts(doc, "animations", "samplers");
    checkNestedCounts(doc, "skins", "joints");
    checkNestedCounts(doc, "scenes", "nodes");
}

} // namespace easel::gltfread
