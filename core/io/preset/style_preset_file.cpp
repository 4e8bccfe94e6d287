// Style preset files: presets/styles/<id>.json (docs/presets.md).
#include "io/preset/preset_file.h"
#include "io/preset/preset_json.h"

#include "io/files.h"
#include "scene/control.h"
#include "style/param_json.h"
#include "style/style.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace easel {
using namespace presetio;

namespace {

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

// A style preset's "controls": {"offsets": {"<map>.<channel>": number}, "noise": {"<map>.<channel>":
// {enabled, space, scale, intensity, shift}}}. Offsets are kept within +-10 (the shaders' range).
bool readControls(Reader& r, const ojson& j, Stylization::Controls& out) {
    if (!j.is_object())
        return r.fail("controls", "expected an object {offsets, noise}, found " + typeName(j));
    for (const auto& [key, value] : j.items()) {
        if (key != "offsets" && key != "noise") {
            r.unknown(fieldName("controls", key));
            continue;
        }
        const std::string field = "controls." + key;
        if (!value.is_object())
            return r.fail(field, "expected an object keyed by control channel, found " + typeName(value));
        for (const auto& [name, v] : value.items()) {
            const std::string f = fieldName(field, name);
            auto ch = parseControlChannel(name);
            if (!ch) {
                r.unknown(f);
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

} // namespace

PresetLoad<StylePreset> parseStylePreset(const std::string& text, const std::string& source,
                                         const std::string& baseDir) {
    PresetLoad<StylePreset> out;
    Reader r(source);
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
        r.fail("style", "unknown style " + quotedText(p.style) + "; expected one of " + styleNames());
        return refuse();
    }
    for (const ParamDecl* d : stylePresetDecls(*style)) p.params[d->name] = d->defaultValue;

    std::string textureField = "substrate.substrateTexture"; // where the paper file was read
    for (const auto& [key, value] : root.items()) {
        if (key == "version" || key == "name" || key == "description" || key == "style") continue;
        if (key == "controls") {
            if (!readControls(r, value, p.controls)) return refuse();
            continue;
        }
        if (std::find(kStyleSections.begin(), kStyleSections.end(), key) == kStyleSections.end()) {
            r.unknown(fieldName("", key));
            continue;
        }
        if (!value.is_object()) {
            r.fail(key, "expected an object of parameter values, found " + typeName(value));
            return refuse();
        }
        for (const auto& [name, v] : value.items()) {
            const ParamDecl* decl = findParam(*style, name);
            if (!decl) {
                r.unknown(fieldName(key, name));
                continue;
            }
            const std::string field = key + "." + name;
            if (!readParam(r, field, *decl, v, p.params)) return refuse();
            if (styleSection(*decl) != key)
                r.warn(field, "belongs in \"" + styleSection(*decl) + "\"; read anyway");
            if (decl->name == "substrateTexture") textureField = field;
        }
    }
    // The paper file: inside the preset's folder (or a trusted one), else the procedural paper.
    std::string& tex = std::get<std::string>(p.params["substrateTexture"]);
    if (!tex.empty())
        tex = presetFilePath(r, textureField, tex, baseDir, "the procedural paper is used").value_or("");
    out.preset = std::move(p);
    out.warnings = r.takeWarnings();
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
    // A paper outside the preset's folder would be refused when the preset is loaded: it is copied beside
    // the preset as "<stem>-substrate.<ext>".
    auto it = preset.params.find("substrateTexture");
    const std::string* tex = it == preset.params.end() ? nullptr : std::get_if<std::string>(&it->second);
    if (tex && !tex->empty()) {
        StylePreset copy = preset;
        copy.params["substrateTexture"] = fileForSave(*tex, path, "substrate");
        writeTextFileAtomically(path, stylePresetToJson(copy, presetBaseDir(path)));
        return;
    }
    writeTextFileAtomically(path, stylePresetToJson(preset, presetBaseDir(path)));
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

} // namespace easel
