// Material preset files: presets/materials/<id>.json (docs/presets.md), and applying them with their
// texture files.
#include "io/preset/preset_file.h"
#include "io/preset/preset_json.h"

#include "io/files.h"
#include "io/image.h"
#include "scene/control.h"
#include "scene/message.h"
#include "style/material_decl.h"
#include "style/param_json.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace easel {
namespace fs = std::filesystem;
using namespace presetio;

namespace {

std::string guessMime(const std::vector<unsigned char>& b, const std::string& declared) {
    if (!declared.empty()) return declared;
    if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image/jpeg";
    return "image/png";
}

std::string mimeForPath(const std::string& path) {
    const std::string ext = lower(fs::path(path).extension().string());
    if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
    if (ext == ".png") return "image/png";
    return "";
}

// One entry of "textures": slot -> file, confined to the preset's folder. False only on a refusal.
bool readTexture(Reader& r, const std::string& field, const std::string& slot, const ojson& v,
                 MaterialKind kind, const std::string& baseDir, MaterialPreset& p) {
    if (!v.is_string()) return r.fail(field, "expected a file path (string), found " + typeName(v));
    const auto slots = materialTextureSlots(kind);
    if (std::find(slots.begin(), slots.end(), slot) == slots.end()) {
        r.unknown(field);
        return true;
    }
    const std::string file = v.get<std::string>();
    if (file.empty()) {
        r.warn(field, "empty path ignored");
        return true;
    }
    auto path = presetFilePath(r, field, file, baseDir, "the slot is left unchanged");
    if (!path) return true;
    std::error_code ec;
    if (!fs::is_regular_file(*path, ec)) {
        r.warn(field, "texture file " + quotedText(file) + " not found; the slot is left unchanged");
        return true;
    }
    PresetTexture t;
    t.path = *path;
    p.textures[slot] = t;
    return true;
}

} // namespace

PresetLoad<MaterialPreset> parseMaterialPreset(const std::string& text, const std::string& source,
                                               const std::string& baseDir) {
    PresetLoad<MaterialPreset> out;
    Reader r(source);
    auto refuse = [&] { return refusal<MaterialPreset>(r); };
    ojson root;
    if (!parseRoot(r, text, root)) return refuse();
    MaterialPreset p;
    if (!readHeader(r, root, p.name, p.description)) return refuse();
    const std::string kinds = "\"painterly\" or \"proxy\"";
    std::optional<std::string> kindName = requiredString(r, root, "kind", kinds);
    if (!kindName) return refuse();
    if (!parseMaterialKind(*kindName, p.kind)) {
        r.fail("kind", "unknown kind " + quotedText(*kindName) + "; expected " + kinds);
        return refuse();
    }
    const ParamSet& decls = materialParams(p.kind);
    for (const auto& d : decls.decls()) p.params[d.name] = d.defaultValue;

    for (const auto& [key, value] : root.items()) {
        if (key == "version" || key == "name" || key == "description" || key == "kind") continue;
        if (key != "params" && key != "noise" && key != "textures") {
            r.unknown(fieldName("", key));
            continue;
        }
        if (!value.is_object()) {
            r.fail(key, "expected an object, found " + typeName(value));
            return refuse();
        }
        for (const auto& [name, v] : value.items()) {
            const std::string field = fieldName(key, name);
            if (key == "params") {
                const ParamDecl* decl = decls.find(name);
                if (!decl) {
                    r.unknown(field);
                    continue;
                }
                if (!readParam(r, field, *decl, v, p.params)) return refuse();
            } else if (key == "noise") {
                auto ch = parseControlChannel(name);
                if (!ch) {
                    r.unknown(field);
                    continue;
                }
                if (!readNoiseChannel(r, field, v, p.noise[static_cast<size_t>(ch->index())]))
                    return refuse();
            } else if (!readTexture(r, field, name, v, p.kind, baseDir, p)) {
                return refuse();
            }
        }
    }
    out.preset = std::move(p);
    out.warnings = r.takeWarnings();
    return out;
}

PresetLoad<MaterialPreset> loadMaterialPreset(const std::string& path) {
    return loadPresetFile<MaterialPreset>(path, parseMaterialPreset);
}

void saveMaterialPreset(const MaterialPreset& preset, const std::string& path) {
    const std::string base = presetBaseDir(path);
    const std::string stem = fs::path(path).stem().string();
    ojson root = presetHeader(preset.name, preset.description);
    root["kind"] = materialKindName(preset.kind);
    ojson params = ojson::object();
    for (const auto& d : materialParams(preset.kind).decls()) {
        auto it = preset.params.find(d.name);
        params[d.name] = ordered(paramToJson(d, it == preset.params.end() ? d.defaultValue : it->second));
    }
    root["params"] = params;
    ojson noise = ojson::object();
    for (int i = 0; i < kControlChannelCount; ++i) {
        const NoiseFx& n = preset.noise[static_cast<size_t>(i)];
        if (n == NoiseFx{}) continue;
        noise[std::string(controlChannelName(ControlChannel::fromIndex(i)))] = noiseToJson(n);
    }
    root["noise"] = noise;
    ojson textures = ojson::object();
    for (const auto& [slot, t] : preset.textures) {
        if (!t.path.empty()) {
            // A file outside the preset's folder is copied beside it (loading would refuse it).
            textures[slot] = relativePath(fileForSave(t.path, path, slot), base);
        } else if (!t.encoded.empty()) {
            const std::string ext = guessMime(t.encoded, t.mimeType) == "image/jpeg" ? ".jpg" : ".png";
            const std::string file = stem + "-" + slot + ext;
            writeBytesFileAtomically((fs::path(base) / file).string(), t.encoded);
            textures[slot] = file;
        }
    }
    root["textures"] = textures;
    writeTextFileAtomically(path, root.dump(2) + "\n");
}

MaterialPreset materialPresetFromMaterial(const Material& material, const std::vector<Texture>& textures,
                                          const std::string& name, const std::string& textureBaseDir) {
    MaterialPreset p;
    p.name = name;
    p.kind = material.kind;
    for (const auto& d : materialParams(material.kind).decls()) {
        ParamValue v = d.defaultValue;
        if (auto it = material.painterly.find(d.name); it != material.painterly.end()) {
            ParamValue candidate = it->second;
            bool clamped = false;
            if (!validateParam(d, candidate, clamped)) v = candidate;
        }
        p.params[d.name] = v;
    }
    p.noise = material.noise;
    for (const auto& slot : materialTextureSlots(material.kind)) {
        const TextureRef* ref = materialTextureSlot(material, slot);
        if (!ref || ref->texture < 0 || static_cast<size_t>(ref->texture) >= textures.size()) continue;
        const Texture& tex = textures[static_cast<size_t>(ref->texture)];
        PresetTexture t;
        if (!tex.uri.empty() && tex.uri.rfind("data:", 0) != 0) {
            t.path = resolvePath(tex.uri, textureBaseDir.empty() ? "." : textureBaseDir);
        } else if (!tex.encoded.empty()) {
            t.encoded = tex.encoded;
            t.mimeType = guessMime(tex.encoded, tex.mimeType);
        } else {
            continue;
        }
        p.textures[slot] = std::move(t);
    }
    return p;
}

std::vector<std::string> applyMaterialPreset(const MaterialPreset& preset, Material& material,
                                             std::vector<Texture>& textures) {
    std::vector<std::string> warnings;
    material.kind = preset.kind;
    material.painterly.clear();
    const ParamSet& decls = materialParams(preset.kind);
    for (const auto& d : decls.decls()) {
        auto it = preset.params.find(d.name);
        if (it != preset.params.end() && it->second != d.defaultValue)
            material.painterly[d.name] = it->second;
    }
    material.noise = preset.noise;
    for (const auto& [slot, t] : preset.textures) {
        TextureRef* ref = materialTextureSlot(material, slot);
        if (!ref) continue;
        int index = -1;
        if (!t.path.empty()) {
            for (size_t i = 0; i < textures.size(); ++i)
                if (textures[i].uri == t.path) index = static_cast<int>(i);
        }
        if (index < 0) {
            Texture tex;
            try {
                tex.encoded = t.path.empty() ? t.encoded : readFileBytes(t.path);
                tex.uri = t.path;
                tex.name = t.path.empty() ? preset.name + "-" + slot : fs::path(t.path).stem().string();
                tex.mimeType = t.path.empty() ? guessMime(t.encoded, t.mimeType) : mimeForPath(t.path);
                decodeTexture(tex, t.path.empty() ? tex.name : t.path);
            } catch (const std::exception& e) {
                warnings.push_back(boundedLine("material preset " + quotedText(preset.name) + ": texture '" +
                                               slot + "': " + e.what() + "; the slot is left unchanged"));
                continue;
            }
            textures.push_back(std::move(tex));
            index = static_cast<int>(textures.size()) - 1;
        }
        *ref = TextureRef{};
        ref->texture = index;
    }
    return warnings;
}

PresetApplyResult applyMaterialPresetFile(const std::string& path, Material& material,
                                          std::vector<Texture>& textures) {
    PresetApplyResult res;
    auto r = loadMaterialPreset(path);
    if (!r.ok()) {
        res.error = r.error;
        return res;
    }
    res.warnings = std::move(r.warnings);
    auto w = applyMaterialPreset(*r.preset, material, textures);
    res.warnings.insert(res.warnings.end(), w.begin(), w.end());
    res.ok = true;
    return res;
}

} // namespace easel
