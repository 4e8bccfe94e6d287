#include "io/preset_file.h"

#include "io/files.h"
#include "io/image.h"
#include "scene/control.h"
#include "style/material_decl.h"
#include "style/param_json.h"
#include "style/style.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace easel {
namespace fs = std::filesystem;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

constexpr int kFormatVersion = 2; // 2: style presets carry "controls"

// Parsing context: collects warnings and the first error, each prefixed with the file name.
struct Reader {
    std::string source;
    std::vector<std::string> warnings;
    std::string error;
    void warn(const std::string& field, const std::string& what) {
        warnings.push_back(source + ": " + (field.empty() ? "" : field + ": ") + what);
    }
    bool fail(const std::string& field, const std::string& what) {
        error = source + ": " + (field.empty() ? "" : field + ": ") + what;
        return false;
    }
};

// JSON -> ordered JSON for the small values paramToJson produces (scalars and arrays of numbers).
ojson ordered(const json& j) {
    if (j.is_array()) {
        ojson a = ojson::array();
        for (const auto& e : j) a.push_back(ordered(e));
        return a;
    }
    if (j.is_boolean()) return j.get<bool>();
    if (j.is_number_integer()) return j.get<long long>();
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) return j.get<std::string>();
    return nullptr;
}

std::string typeName(const ojson& j) {
    return jsonTypeName(json::parse(j.dump()));
}

// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string jsonProblem(const ojson::exception& e) {
    std::string what = e.what();
    if (!what.empty() && what[0] == '[') {
        const size_t end = what.find("] ");
        if (end != std::string::npos) what.erase(0, end + 2);
    }
    return what;
}

// Presets are a few levels deep; deeper nesting (100,000 arrays in a value) would overflow the stack in
// nlohmann's recursive dump and destructor. Counted without recursion, outside strings, before parsing.
constexpr int kMaxPresetNesting = 64;
bool nestedTooDeep(const std::string& text) {
    int depth = 0;
    bool inString = false, escaped = false;
    for (char c : text) {
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxPresetNesting) return true;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return false;
}

bool parseRoot(Reader& r, const std::string& text, ojson& root) {
    if (nestedTooDeep(text))
        return r.fail("", "values nested deeper than " + std::to_string(kMaxPresetNesting) + " levels");
    try {
        root = ojson::parse(text);
    } catch (const ojson::exception& e) { // a syntax error, or a number that does not fit (1e999)
        return r.fail("", "not valid JSON (" + jsonProblem(e) + ")");
    }
    if (!root.is_object())
        return r.fail("", "expected a JSON object at the top level, found " + typeName(root));
    return true;
}

// Common top-level fields: version, name, description.
bool readHeader(Reader& r, const ojson& root, std::string& name, std::string& description) {
    if (auto it = root.find("version"); it != root.end()) {
        if (!it->is_number()) return r.fail("version", "expected a number, found " + typeName(*it));
        if (it->get<double>() > kFormatVersion)
            r.warn("version",
                   "written by a newer Easel (version " + it->dump() + "); unknown fields are ignored");
    }
    name = fs::path(r.source).stem().string();
    if (auto it = root.find("name"); it != root.end()) {
        if (!it->is_string()) return r.fail("name", "expected a string, found " + typeName(*it));
        name = it->get<std::string>();
    }
    if (auto it = root.find("description"); it != root.end()) {
        if (!it->is_string()) return r.fail("description", "expected a string, found " + typeName(*it));
        description = it->get<std::string>();
    }
    return true;
}

// Reads one declared value into `values`; false (with the error set) for a wrong type.
bool readParam(Reader& r, const std::string& field, const ParamDecl& decl, const ojson& j,
               ParamValues& values) {
    ParamReadResult res = paramFromJson(decl, json::parse(j.dump()));
    if (res.error) return r.fail(field, *res.error);
    if (res.warning) r.warn(field, *res.warning);
    values[decl.name] = res.value;
    return true;
}

// ---- style ----

// The file section of a declared parameter: framework Colour and Substrate groups have their own
// sections; everything else (style parameters, atmosphere, depth, output) is in "params".
std::string styleSection(const ParamDecl& decl) {
    if (frameworkDecl().params.find(decl.name)) {
        if (decl.group == "Colour") return "colour";
        if (decl.group == "Substrate") return "substrate";
    }
    return "params";
}

const std::vector<std::string> kStyleSections = {"params", "substrate", "colour"};

std::string styleNames() {
    std::string s;
    for (const auto& st : styleDecls()) s += (s.empty() ? "" : ", ") + st.name;
    return s;
}

// ---- material ----

std::string guessMime(const std::vector<unsigned char>& b, const std::string& declared) {
    if (!declared.empty()) return declared;
    if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image/jpeg";
    return "image/png";
}

std::string mimeForPath(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
    if (ext == ".png") return "image/png";
    return "";
}

bool readNoiseChannel(Reader& r, const std::string& field, const ojson& j, NoiseFx& out) {
    if (!j.is_object())
        return r.fail(field,
                      "expected an object {enabled, space, scale, intensity, shift}, found " + typeName(j));
    ParamValues v;
    for (const auto& [key, value] : j.items()) {
        const ParamDecl* decl = noiseParams().find(key);
        if (!decl) {
            r.warn(field + "." + key, "unknown NoiseFX field ignored");
            continue;
        }
        if (!readParam(r, field + "." + key, *decl, value, v)) return false;
    }
    const ParamSet& p = noiseParams();
    out.enabled = paramBool(v, *p.find("enabled"));
    parseNoiseSpace(paramEnum(v, *p.find("space")), out.space);
    out.scale = static_cast<float>(paramNumber(v, *p.find("scale")));
    out.intensity = static_cast<float>(paramNumber(v, *p.find("intensity")));
    out.shift = static_cast<float>(paramNumber(v, *p.find("shift")));
    return true;
}

ojson noiseToJson(const NoiseFx& n) {
    ojson o = ojson::object();
    o["enabled"] = n.enabled;
    o["space"] = noiseSpaceName(n.space);
    o["scale"] = static_cast<double>(n.scale);
    o["intensity"] = static_cast<double>(n.intensity);
    o["shift"] = static_cast<double>(n.shift);
    return o;
}

// A style preset's "controls": {"offsets": {"<map>.<channel>": number}, "noise": {"<map>.<channel>":
// {enabled, space, scale, intensity, shift}}}. Offsets are kept within +-10 (the shaders' range).
bool readControls(Reader& r, const ojson& j, Stylization::Controls& out) {
    if (!j.is_object())
        return r.fail("controls", "expected an object {offsets, noise}, found " + typeName(j));
    for (const auto& [key, value] : j.items()) {
        const std::string field = "controls." + key;
        if (key != "offsets" && key != "noise") {
            r.warn(field, "unknown key ignored (expected \"offsets\" or \"noise\")");
            continue;
        }
        if (!value.is_object())
            return r.fail(field, "expected an object keyed by control channel, found " + typeName(value));
        for (const auto& [name, v] : value.items()) {
            const std::string f = field + "." + name;
            auto ch = parseControlChannel(name);
            if (!ch) {
                r.warn(f, "unknown control channel ignored (expected names like \"pigment.density\")");
                continue;
            }
            const auto i = static_cast<size_t>(ch->index());
            if (key == "noise") {
                if (!readNoiseChannel(r, f, v, out.noise[i])) return false;
                continue;
            }
            if (!v.is_number()) return r.fail(f, "expected a number, found " + typeName(v));
            double x = v.get<double>();
            if (!std::isfinite(x)) return r.fail(f, "expected a finite number");
            if (x < -10.0 || x > 10.0) {
                r.warn(f, "offset " + v.dump() + " clamped to -10..10");
                x = std::clamp(x, -10.0, 10.0);
            }
            out.offset[i] = static_cast<float>(x);
        }
    }
    return true;
}

ojson controlsToJson(const Stylization::Controls& c) {
    ojson o = ojson::object(), offsets = ojson::object(), noise = ojson::object();
    for (int i = 0; i < kControlChannelCount; ++i) {
        const std::string name(controlChannelName(ControlChannel::fromIndex(i)));
        if (c.offset[static_cast<size_t>(i)] != 0.0f)
            offsets[name] = static_cast<double>(c.offset[static_cast<size_t>(i)]);
        if (c.noise[static_cast<size_t>(i)] != NoiseFx{})
            noise[name] = noiseToJson(c.noise[static_cast<size_t>(i)]);
    }
    if (!offsets.empty()) o["offsets"] = offsets;
    if (!noise.empty()) o["noise"] = noise;
    return o;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// The value of the required string field `key`; nullopt after a refusal ("missing; expected <expected>" or
// the wrong type).
std::optional<std::string> requiredString(Reader& r, const ojson& root, const char* key,
                                          const std::string& expected) {
    auto it = root.find(key);
    if (it == root.end()) {
        r.fail(key, "missing; expected " + expected);
        return std::nullopt;
    }
    if (!it->is_string()) {
        r.fail(key, "expected a string, found " + typeName(*it));
        return std::nullopt;
    }
    return it->get<std::string>();
}

// What parsing a preset of type T returns on a refusal: the reader's error, no warnings.
template <class T> PresetLoad<T> refusal(const Reader& r) {
    PresetLoad<T> out;
    out.error = r.error;
    return out;
}

// Reads `path` and parses it with `parse` (a read error is the refusal).
template <class T>
PresetLoad<T> loadPresetFile(const std::string& path,
                             PresetLoad<T> (*parse)(const std::string&, const std::string&,
                                                    const std::string&)) {
    std::string text;
    try {
        text = readFileText(path);
    } catch (const std::exception& e) {
        PresetLoad<T> out;
        out.error = e.what();
        return out;
    }
    return parse(text, path, absoluteDir(path));
}

// The fields every preset file starts with.
ojson presetHeader(const std::string& name, const std::string& description) {
    ojson root = ojson::object();
    root["version"] = kFormatVersion;
    root["name"] = name;
    if (!description.empty()) root["description"] = description;
    return root;
}

} // namespace

// ---- style presets ---------------------------------------------------------------------------------

PresetLoad<StylePreset> parseStylePreset(const std::string& text, const std::string& source,
                                         const std::string& baseDir) {
    PresetLoad<StylePreset> out;
    Reader r{source, {}, {}};
    auto refuse = [&] { return refusal<StylePreset>(r); };
    ojson root;
    if (!parseRoot(r, text, root)) return refuse();
    StylePreset p;
    if (!readHeader(r, root, p.name, p.description)) return refuse();
    std::optional<std::string> styleName = requiredString(r, root, "style", "one of " + styleNames());
    if (!styleName) return refuse();
    p.style = *styleName;
    const StyleDecl* style = findStyle(p.style);
    if (!style) {
        r.fail("style", "unknown style '" + p.style + "'; expected one of " + styleNames());
        return refuse();
    }
    for (const ParamDecl* d : stylePresetDecls(*style)) p.params[d->name] = d->defaultValue;

    for (const auto& [key, value] : root.items()) {
        if (key == "version" || key == "name" || key == "description" || key == "style") continue;
        if (key == "controls") {
            if (!readControls(r, value, p.controls)) return refuse();
            continue;
        }
        if (std::find(kStyleSections.begin(), kStyleSections.end(), key) == kStyleSections.end()) {
            r.warn(key, "unknown key ignored");
            continue;
        }
        if (!value.is_object()) {
            r.fail(key, "expected an object of parameter values, found " + typeName(value));
            return refuse();
        }
        for (const auto& [name, v] : value.items()) {
            const std::string field = key + "." + name;
            const ParamDecl* decl = findParam(*style, name);
            if (!decl) {
                r.warn(field, "unknown parameter for style '" + p.style + "' ignored");
                continue;
            }
            if (!readParam(r, field, *decl, v, p.params)) return refuse();
            if (styleSection(*decl) != key)
                r.warn(field, "belongs in \"" + styleSection(*decl) + "\"; read anyway");
        }
    }
    std::string& tex = std::get<std::string>(p.params["substrateTexture"]);
    if (!tex.empty()) tex = resolvePath(tex, baseDir);
    out.preset = std::move(p);
    out.warnings = std::move(r.warnings);
    return out;
}

PresetLoad<StylePreset> loadStylePreset(const std::string& path) {
    return loadPresetFile<StylePreset>(path, parseStylePreset);
}

std::string stylePresetToJson(const StylePreset& preset, const std::string& baseDir) {
    const StyleDecl* style = findStyle(preset.style);
    if (!style)
        throw std::invalid_argument("style preset '" + preset.name + "': unknown style '" + preset.style +
                                    "'");
    ojson root = presetHeader(preset.name, preset.description);
    root["style"] = preset.style;
    for (const auto& s : kStyleSections) root[s] = ojson::object();
    for (const ParamDecl* d : stylePresetDecls(*style)) {
        auto it = preset.params.find(d->name);
        ParamValue v = it == preset.params.end() ? d->defaultValue : it->second;
        if (d->name == "substrateTexture" && !std::get<std::string>(v).empty())
            v = relativePath(std::get<std::string>(v), baseDir);
        root[styleSection(*d)][d->name] = ordered(paramToJson(*d, v));
    }
    if (!preset.controls.empty()) root["controls"] = controlsToJson(preset.controls);
    return root.dump(2) + "\n";
}

void saveStylePreset(const StylePreset& preset, const std::string& path) {
    writeTextFileAtomically(path, stylePresetToJson(preset, absoluteDir(path)));
}

PresetApplyResult applyStylePresetFile(const std::string& path, Stylization& stylization) {
    PresetApplyResult res;
    auto r = loadStylePreset(path);
    if (!r.ok()) {
        res.error = r.error;
        return res;
    }
    res.warnings = std::move(r.warnings);
    auto w = applyStylePreset(*r.preset, stylization);
    res.warnings.insert(res.warnings.end(), w.begin(), w.end());
    res.ok = true;
    return res;
}

// ---- material presets ------------------------------------------------------------------------------

PresetLoad<MaterialPreset> parseMaterialPreset(const std::string& text, const std::string& source,
                                               const std::string& baseDir) {
    PresetLoad<MaterialPreset> out;
    Reader r{source, {}, {}};
    auto refuse = [&] { return refusal<MaterialPreset>(r); };
    ojson root;
    if (!parseRoot(r, text, root)) return refuse();
    MaterialPreset p;
    if (!readHeader(r, root, p.name, p.description)) return refuse();
    const std::string kinds = "\"painterly\" or \"proxy\"";
    std::optional<std::string> kindName = requiredString(r, root, "kind", kinds);
    if (!kindName) return refuse();
    if (!parseMaterialKind(*kindName, p.kind)) {
        r.fail("kind", "unknown kind '" + *kindName + "'; expected " + kinds);
        return refuse();
    }
    const ParamSet& decls = materialParams(p.kind);
    for (const auto& d : decls.decls()) p.params[d.name] = d.defaultValue;
    const auto slots = materialTextureSlots(p.kind);

    for (const auto& [key, value] : root.items()) {
        if (key == "version" || key == "name" || key == "description" || key == "kind") continue;
        if (key != "params" && key != "noise" && key != "textures") {
            r.warn(key, "unknown key ignored");
            continue;
        }
        if (!value.is_object()) {
            r.fail(key, "expected an object, found " + typeName(value));
            return refuse();
        }
        for (const auto& [name, v] : value.items()) {
            const std::string field = key + "." + name;
            if (key == "params") {
                const ParamDecl* decl = decls.find(name);
                if (!decl) {
                    r.warn(field, std::string("unknown ") + materialKindName(p.kind) + " attribute ignored");
                    continue;
                }
                if (!readParam(r, field, *decl, v, p.params)) return refuse();
            } else if (key == "noise") {
                auto ch = parseControlChannel(name);
                if (!ch) {
                    r.warn(field,
                           "unknown control channel ignored (expected names like \"pigment.density\")");
                    continue;
                }
                if (!readNoiseChannel(r, field, v, p.noise[static_cast<size_t>(ch->index())]))
                    return refuse();
            } else {
                if (!v.is_string()) {
                    r.fail(field, "expected a file path (string), found " + typeName(v));
                    return refuse();
                }
                if (std::find(slots.begin(), slots.end(), name) == slots.end()) {
                    r.warn(field, std::string("no such texture slot for a ") + materialKindName(p.kind) +
                                      " material; ignored");
                    continue;
                }
                const std::string file = v.get<std::string>();
                if (file.empty()) {
                    r.warn(field, "empty path ignored");
                    continue;
                }
                PresetTexture t;
                t.path = resolvePath(file, baseDir);
                std::error_code ec;
                if (!fs::is_regular_file(t.path, ec)) {
                    r.warn(field, "texture file '" + t.path + "' not found; the slot is left unchanged");
                    continue;
                }
                p.textures[name] = t;
            }
        }
    }
    out.preset = std::move(p);
    out.warnings = std::move(r.warnings);
    return out;
}

PresetLoad<MaterialPreset> loadMaterialPreset(const std::string& path) {
    return loadPresetFile<MaterialPreset>(path, parseMaterialPreset);
}

void saveMaterialPreset(const MaterialPreset& preset, const std::string& path) {
    const std::string base = absoluteDir(path);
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
            textures[slot] = relativePath(t.path, base);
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
                Image img = decodeImage(tex.encoded, t.path.empty() ? tex.name : t.path);
                tex.width = img.width;
                tex.height = img.height;
                tex.channels = img.channels;
                tex.pixels.resize(img.pixels.size());
                for (size_t i = 0; i < img.pixels.size(); ++i)
                    tex.pixels[i] =
                        static_cast<unsigned char>(std::clamp(img.pixels[i], 0.0f, 1.0f) * 255.0f + 0.5f);
            } catch (const std::exception& e) {
                warnings.push_back("material preset '" + preset.name + "': texture '" + slot +
                                   "': " + e.what() + "; the slot is left unchanged");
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

// ---- files and the library -------------------------------------------------------------------------

std::string presetThumbnailPath(const std::string& presetPath) {
    fs::path p(presetPath);
    p.replace_extension(".png");
    return p.string();
}

std::string presetIdForName(const std::string& name) {
    std::string id;
    for (unsigned char c : name) {
        if (std::isalnum(c) && c < 0x80)
            id += static_cast<char>(std::tolower(c));
        else if (c == '_')
            id += '_';
        else if (!id.empty() && id.back() != '-')
            id += '-';
    }
    while (!id.empty() && id.back() == '-') id.pop_back();
    return id;
}

std::string shippedPresetFolder(PresetType type) {
    return (fs::path(EASEL_SOURCE_DIR) / "presets" / (type == PresetType::Style ? "styles" : "materials"))
        .string();
}

PresetLibrary::PresetLibrary(std::string folder, PresetType type, std::string readOnlyFolder)
    : folder_(std::move(folder)), readOnlyFolder_(std::move(readOnlyFolder)), type_(type) {
    refresh();
}

std::string userPresetFolder(PresetType type) {
    const char* xdg = std::getenv("XDG_DATA_HOME");
    const char* home = std::getenv("HOME");
    fs::path base = xdg && *xdg ? fs::path(xdg) : fs::path(home && *home ? home : "/tmp") / ".local/share";
    return (base / "easel" / "presets" / (type == PresetType::Style ? "styles" : "materials")).string();
}

void PresetLibrary::refresh() {
    entries_.clear();
    if (!readOnlyFolder_.empty() && readOnlyFolder_ != folder_) scan(readOnlyFolder_, true);
    scan(folder_, false);
    std::sort(entries_.begin(), entries_.end(), [](const PresetEntry& a, const PresetEntry& b) {
        std::string la = lower(a.name), lb = lower(b.name);
        return la != lb ? la < lb : a.id < b.id;
    });
}

void PresetLibrary::scan(const std::string& folder, bool readOnly) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return;
    for (const auto& f : fs::directory_iterator(folder, ec)) {
        const fs::path& p = f.path();
        if (!f.is_regular_file(ec) || p.extension() != ".json" || p.filename().string().front() == '.')
            continue;
        PresetEntry e;
        e.id = p.stem().string();
        e.path = p.string();
        e.readOnly = readOnly;
        e.thumbnail = presetThumbnailPath(e.path);
        e.hasThumbnail = fs::is_regular_file(e.thumbnail, ec);
        e.name = e.id;
        if (type_ == PresetType::Style) {
            auto r = loadStylePreset(e.path);
            if (r.ok()) {
                e.name = r.preset->name;
                e.style = r.preset->style;
            }
            e.error = r.error;
            e.warnings = r.warnings.size();
        } else {
            auto r = loadMaterialPreset(e.path);
            if (r.ok()) {
                e.name = r.preset->name;
                e.style = materialKindName(r.preset->kind);
            }
            e.error = r.error;
            e.warnings = r.warnings.size();
        }
        std::erase_if(entries_, [&](const PresetEntry& x) { return x.id == e.id; }); // the user's copy wins
        entries_.push_back(std::move(e));
    }
}

std::vector<PresetEntry> PresetLibrary::filter(const std::string& nameContains,
                                               const std::string& style) const {
    std::vector<PresetEntry> out;
    const std::string needle = lower(nameContains);
    for (const auto& e : entries_) {
        if (!style.empty() && e.style != style) continue;
        if (!needle.empty() && lower(e.name).find(needle) == std::string::npos) continue;
        out.push_back(e);
    }
    return out;
}

const PresetEntry* PresetLibrary::find(const std::string& id) const {
    for (const auto& e : entries_)
        if (e.id == id) return &e;
    return nullptr;
}

std::string PresetLibrary::pathFor(const std::string& id) const {
    return (fs::path(folder_) / (id + ".json")).string();
}

PresetLoad<StylePreset> PresetLibrary::loadStyle(const std::string& id) const {
    const PresetEntry* e = find(id);
    return loadStylePreset(e ? e->path : pathFor(id));
}

PresetLoad<MaterialPreset> PresetLibrary::loadMaterial(const std::string& id) const {
    const PresetEntry* e = find(id);
    return loadMaterialPreset(e ? e->path : pathFor(id));
}

namespace {
template <class Save>
PresetResult saveInto(PresetLibrary& lib, const std::string& name, bool overwrite, Save save) {
    PresetResult res;
    const std::string id = presetIdForName(name);
    if (id.empty()) {
        res.status = PresetStatus::InvalidName;
        res.message = "preset name '" + name + "' has no letters or digits";
        return res;
    }
    res.path = lib.pathFor(id);
    std::error_code ec;
    if (fs::exists(res.path, ec) && !overwrite) {
        res.status = PresetStatus::Exists;
        res.message = res.path + ": a preset with this name exists; overwrite it?";
        return res;
    }
    if (const PresetEntry* shipped = lib.find(id); shipped && shipped->readOnly && !overwrite) {
        res.status = PresetStatus::Exists;
        res.message = shipped->name + " is a shipped preset; save your own version in its place?";
        return res;
    }
    try {
        fs::create_directories(lib.folder());
        save(res.path);
    } catch (const std::exception& e) {
        res.status = PresetStatus::Failed;
        res.message = e.what();
    }
    lib.refresh();
    return res;
}
} // namespace

PresetResult PresetLibrary::save(const StylePreset& preset, bool overwrite) {
    if (type_ != PresetType::Style)
        return {PresetStatus::Failed, "",
                folder_ + ": this library holds material presets, not style presets"};
    return saveInto(*this, preset.name, overwrite, [&](const std::string& p) { saveStylePreset(preset, p); });
}

PresetResult PresetLibrary::save(const MaterialPreset& preset, bool overwrite) {
    if (type_ != PresetType::Material)
        return {PresetStatus::Failed, "",
                folder_ + ": this library holds style presets, not material presets"};
    return saveInto(*this, preset.name, overwrite,
                    [&](const std::string& p) { saveMaterialPreset(preset, p); });
}

PresetResult PresetLibrary::rename(const std::string& id, const std::string& newName, bool overwrite) {
    if (const PresetEntry* e = find(id); e && e->readOnly)
        return {PresetStatus::ReadOnly, e->path,
                e->name + " is shipped with Easel and read-only: save a copy under another name"};
    PresetResult res;
    const std::string from = pathFor(id);
    std::error_code ec;
    if (!fs::is_regular_file(from, ec)) return {PresetStatus::NotFound, from, from + ": no such preset"};
    const std::string newId = presetIdForName(newName);
    if (newId.empty())
        return {PresetStatus::InvalidName, "", "preset name '" + newName + "' has no letters or digits"};
    res.path = pathFor(newId);
    if (newId != id && fs::exists(res.path, ec) && !overwrite)
        return {PresetStatus::Exists, res.path, res.path + ": a preset with this name exists; overwrite it?"};
    try {
        const std::string text = readFileText(from);
        ojson root;
        try {
            root = ojson::parse(text);
        } catch (const ojson::exception& e) {
            throw std::runtime_error(from + ": not valid JSON (" + jsonProblem(e) + "); cannot rename");
        }
        if (!root.is_object()) throw std::runtime_error(from + ": not a preset object; cannot rename");
        root["name"] = newName;
        writeTextFileAtomically(res.path, root.dump(2) + "\n");
        if (newId != id) {
            fs::remove(from, ec);
            const std::string thumb = presetThumbnailPath(from);
            if (fs::is_regular_file(thumb, ec)) fs::rename(thumb, presetThumbnailPath(res.path));
        }
    } catch (const std::exception& e) {
        res.status = PresetStatus::Failed;
        res.message = e.what();
    }
    refresh();
    return res;
}

PresetResult PresetLibrary::remove(const std::string& id) {
    if (const PresetEntry* e = find(id); e && e->readOnly)
        return {PresetStatus::ReadOnly, e->path, e->name + " is shipped with Easel and read-only"};
    const std::string path = pathFor(id);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return {PresetStatus::NotFound, path, path + ": no such preset"};
    if (type_ == PresetType::Material) {
        // Textures this preset wrote itself: "<id>-<slot>.*" beside it.
        for (const auto& slot : {"albedo", "normal", "specular", "cookie"})
            for (const auto& ext : {".png", ".jpg"}) {
                fs::path t = fs::path(folder_) / (id + "-" + slot + ext);
                fs::remove(t, ec);
            }
    }
    fs::remove(presetThumbnailPath(path), ec);
    PresetResult res{PresetStatus::Ok, path, ""};
    if (!fs::remove(path, ec) || ec) {
        res.status = PresetStatus::Failed;
        res.message = path + ": cannot delete (" + ec.message() + ")";
    }
    refresh();
    return res;
}

} // namespace easel
