#include "io/gltf/gltf_extensions.h"

#include <algorithm>
#include <map>
#include <optional>

namespace easel::gltfext {

using nlohmann::json;

namespace {

bool endsWith(const std::string& s, std::string_view tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The first texture reference under `j` (`{"index": i}` as the value of a key ending in "Texture") that
// does not name one of `count` textures: "POINTER/index: problem", or nullopt.
std::optional<std::string> badTextureRef(const json& j, const std::string& ptr, size_t count) {
    if (j.is_array()) {
        for (size_t i = 0; i < j.size(); ++i)
            if (auto e = badTextureRef(j[i], ptr + "/" + std::to_string(i), count)) return e;
        return std::nullopt;
    }
    if (!j.is_object()) return std::nullopt;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string p = ptr + "/" + it.key();
        if (it->is_object() && endsWith(it.key(), "Texture") && it->contains("index")) {
            const json& index = (*it)["index"];
            if (!index.is_number_integer() || index.get<long long>() < 0 ||
                static_cast<unsigned long long>(index.get<long long>()) >= count)
                return p + "/index: texture " + index.dump() + " does not exist (" + std::to_string(count) +
                       " textures)";
        }
        if (auto e = badTextureRef(*it, p, count)) return e;
    }
    return std::nullopt;
}

// Extensions that name accessors or buffer views, which a save rewrites, and what they name.
const std::map<std::string, std::string, std::less<>> kNamesRewritten = {
    {"EXT_mesh_gpu_instancing", "accessors"},
    {"EXT_meshopt_compression", "buffer views"},
};

} // namespace

bool acceptedWhenRequired(const std::string& name) {
    static const std::set<std::string> accepted = {"KHR_materials_anisotropy",  "KHR_materials_clearcoat",
                                                   "KHR_materials_dispersion",  "KHR_materials_ior",
                                                   "KHR_materials_iridescence", "KHR_materials_sheen",
                                                   "KHR_materials_specular",    "KHR_materials_transmission",
                                                   "KHR_materials_unlit",       "KHR_materials_volume"};
    return accepted.count(name) > 0;
}

KeptExtensions ExtensionKeeper::keep(const json& object, const std::string& ptr,
                                     std::initializer_list<std::string_view> consumed) {
    if (!object.is_object()) return {};
    auto ext = object.find("extensions");
    if (ext == object.end() || !ext->is_object() || ext->empty()) return {};
    // A texture's extensions that name an image by index (KHR_texture_basisu, EXT_texture_webp ...).
    const bool texture = ptr.rfind("/textures/", 0) == 0;
    json kept = json::object();
    for (auto it = ext->begin(); it != ext->end(); ++it) {
        const std::string& name = it.key();
        if (std::find(consumed.begin(), consumed.end(), name) != consumed.end()) continue;
        const std::string p = ptr + "/extensions/" + name;
        if (auto r = kNamesRewritten.find(name); r != kNamesRewritten.end()) {
            warnings_.push_back(p + ": not kept (it names " + r->second + ", which Easel rewrites on save)");
            continue;
        }
        if (texture && it->is_object() && it->contains("source")) {
            warnings_.push_back(p +
                                "/source: not kept (it names an image, and Easel rewrites images on save)");
            continue;
        }
        if (auto bad = badTextureRef(*it, p, textureCount_)) {
            warnings_.push_back(*bad + "; the extension is not kept");
            continue;
        }
        kept[name] = *it;
    }
    if (kept.empty()) return {};
    collectNames(json{{"extensions", kept}}, names_);
    return kept.dump(-1, ' ', false, json::error_handler_t::replace);
}

void restore(json& object, const KeptExtensions& kept, size_t textureCount) {
    if (kept.empty()) return;
    json k = json::parse(kept, nullptr, false);
    if (k.is_discarded() || !k.is_object()) return;
    for (auto it = k.begin(); it != k.end(); ++it) {
        if (object.contains("extensions") && object["extensions"].contains(it.key())) continue;
        if (badTextureRef(*it, "", textureCount)) continue; // a texture it names is gone: left out
        object["extensions"][it.key()] = *it;
    }
}

void collectNames(const json& doc, std::set<std::string>& names) {
    if (doc.is_array()) {
        for (const json& e : doc) collectNames(e, names);
        return;
    }
    if (!doc.is_object()) return;
    if (auto ext = doc.find("extensions"); ext != doc.end() && ext->is_object())
        for (auto it = ext->begin(); it != ext->end(); ++it) names.insert(it.key());
    for (const json& v : doc) collectNames(v, names);
}

void warnDropped(const json& doc, const std::set<std::string>& kept,
                 std::initializer_list<std::string_view> interpreted, std::vector<std::string>& warnings) {
    std::set<std::string> warned;
    auto dropped = [&](const json& object, const std::string& ptr, const std::string& what) {
        if (!object.is_object()) return;
        auto ext = object.find("extensions");
        if (ext == object.end() || !ext->is_object()) return;
        for (auto it = ext->begin(); it != ext->end(); ++it) {
            if (!warned.insert(what + " " + it.key()).second) continue;
            warnings.push_back(ptr + "/extensions/" + it.key() + ": not kept (Easel rewrites " + what +
                               " on save)");
        }
    };
    auto each = [&](const json& parent, const char* key, const std::string& ptr, const std::string& what) {
        auto a = parent.find(key);
        if (a == parent.end() || !a->is_array()) return;
        for (size_t i = 0; i < a->size(); ++i)
            dropped((*a)[i], ptr + "/" + key + "/" + std::to_string(i), what);
    };
    if (auto asset = doc.find("asset"); asset != doc.end()) dropped(*asset, "/asset", "the asset");
    each(doc, "accessors", "", "accessors");
    each(doc, "bufferViews", "", "buffer views");
    each(doc, "buffers", "", "buffers");
    each(doc, "images", "", "images");
    each(doc, "samplers", "", "samplers");
    each(doc, "animations", "", "animations");
    if (auto anims = doc.find("animations"); anims != doc.end() && anims->is_array())
        for (size_t i = 0; i < anims->size(); ++i) {
            const std::string p = "/animations/" + std::to_string(i);
            each((*anims)[i], "channels", p, "animations");
            each((*anims)[i], "samplers", p, "animations");
        }
    if (auto ext = doc.find("extensions"); ext != doc.end() && ext->is_object())
        if (auto kl = ext->find("KHR_lights_punctual"); kl != ext->end() && kl->is_object())
            each(*kl, "lights", "/extensions/KHR_lights_punctual", "lights");
    auto used = doc.find("extensionsUsed");
    if (used == doc.end() || !used->is_array()) return;
    std::set<std::string> seen;
    collectNames(doc, seen);
    for (const json& e : *used) {
        if (!e.is_string()) continue;
        const std::string name = e.get<std::string>();
        if (kept.count(name) || seen.count(name) ||
            std::find(interpreted.begin(), interpreted.end(), name) != interpreted.end())
            continue; // kept, interpreted, or warned about where it is used
        warnings.push_back("/extensionsUsed: " + name +
                           " is not supported and not kept (no object Easel keeps uses it)");
    }
}

} // namespace easel::gltfext
