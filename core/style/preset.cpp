#include "style/preset.h"

#include "style/material_decl.h"

#include <filesystem>
#include <stdexcept>

namespace easel {
namespace fs = std::filesystem;

std::vector<const ParamDecl*> stylePresetDecls(const StyleDecl& style) {
    std::vector<const ParamDecl*> out;
    for (const auto& d : frameworkDecl().params.decls()) out.push_back(&d);
    for (const auto& d : style.params.decls())
        if (!frameworkDecl().params.find(d.name)) out.push_back(&d);
    return out;
}

StylePreset stylePresetFromStylization(const Stylization& st, const std::string& name) {
    const StyleDecl* style = findStyle(st.style);
    if (!style) throw std::invalid_argument("unknown style '" + st.style + "'");
    StylePreset p;
    p.name = name;
    p.style = st.style;
    p.controls = st.controls;
    for (const ParamDecl* d : stylePresetDecls(*style)) {
        ParamValue v = d->defaultValue;
        if (auto it = st.params.find(d->name); it != st.params.end()) {
            ParamValue candidate = it->second;
            bool clamped = false;
            if (!validateParam(*d, candidate, clamped)) v = candidate;
        }
        p.params[d->name] = v;
    }
    return p;
}

std::vector<std::string> applyStylePreset(const StylePreset& preset, Stylization& stylization) {
    const StyleDecl* style = findStyle(preset.style);
    if (!style)
        throw std::invalid_argument("style preset '" + preset.name + "': unknown style '" + preset.style +
                                    "'");
    std::vector<std::string> warnings;
    Stylization next;
    next.style = preset.style; // the style first, then its values
    next.controls = preset.controls;
    for (const ParamDecl* d : stylePresetDecls(*style)) {
        auto it = preset.params.find(d->name);
        ParamValue v = it == preset.params.end() ? d->defaultValue : it->second;
        if (d->name == "substrateTexture") {
            const std::string& file = std::get<std::string>(v);
            std::error_code ec;
            if (!file.empty() && !fs::is_regular_file(file, ec)) {
                warnings.push_back("style preset '" + preset.name + "': substrate file '" + file +
                                   "' not found; using the procedural paper");
                v = std::string();
            }
        }
        if (v != d->defaultValue) next.params[d->name] = v;
    }
    stylization = std::move(next);
    return warnings;
}

std::vector<std::string> materialTextureSlots(MaterialKind kind) {
    if (kind == MaterialKind::Proxy) return {"cookie"};
    return {"albedo", "normal", "specular"};
}

TextureRef* materialTextureSlot(Material& m, const std::string& slot) {
    if (slot == "albedo") return &m.baseColorTexture;
    if (slot == "normal") return &m.normalTexture;
    if (slot == "specular") return &m.specularTexture;
    if (slot == "cookie") return &m.cookieTexture;
    return nullptr;
}

const TextureRef* materialTextureSlot(const Material& m, const std::string& slot) {
    return materialTextureSlot(const_cast<Material&>(m), slot);
}

} // namespace easel
