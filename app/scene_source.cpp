#include "scene_source.h"

#include "io/preset/preset_file.h"
#include "io/scene_io.h"
#include "scene/primitives.h"
#include "style/style.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace easel::app {

Scene openScene(const std::string& path) {
    if (!path.empty()) return loadScene(path);
    // The bundled demo shows the shipped default look (cold-press paper, pooled edges, pigment turbulence),
    // which carries scene-wide controls the bare style defaults do not.
    Scene scene = makeDemoScene();
    const std::string preset = shippedPresetFolder(PresetType::Style) + "/" + kDemoStylePreset;
    PresetApplyResult r = applyStylePresetFile(preset, scene.stylization);
    if (!r.ok) std::fprintf(stderr, "easel: warning: the demo's look: %s\n", r.error.c_str());
    for (const auto& w : r.warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
    return scene;
}

void applyOverrides(Scene& scene, const Options& options) {
    if (!options.preset.empty()) {
        PresetApplyResult r = applyStylePresetFile(options.preset, scene.stylization);
        if (!r.ok) throw std::runtime_error("--preset: " + r.error);
        for (const auto& w : r.warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
    }
    if (!options.materialPreset.empty()) {
        if (scene.materials.empty())
            throw std::runtime_error("--material-preset: the scene has no materials");
        // Read once, applied to every material; each warning is printed once.
        PresetLoad<MaterialPreset> r = loadMaterialPreset(options.materialPreset);
        if (!r.ok()) throw std::runtime_error("--material-preset: " + r.error);
        std::vector<std::string> warnings = r.warnings;
        for (Material& m : scene.materials)
            for (const auto& w : applyMaterialPreset(*r.preset, m, scene.textures))
                if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
        for (const auto& w : warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
    }
    if (!options.style.empty()) {
        if (!findStyle(options.style)) {
            std::string names;
            for (const auto& s : styleDecls()) names += (names.empty() ? "" : ", ") + s.name;
            throw std::runtime_error("--style: unknown style '" + options.style + "' (known: " + names + ")");
        }
        scene.stylization.style = options.style;
    }
    if (options.params.empty()) return;
    // A scene may name a style this build does not have (it loads with a warning): --param has no
    // declarations to check against then.
    const StyleDecl* found = findStyle(scene.stylization.style);
    if (!found) {
        std::string names;
        for (const auto& s : styleDecls()) names += (names.empty() ? "" : ", ") + s.name;
        throw std::runtime_error("--param: the scene's style '" + scene.stylization.style +
                                 "' is not known to this build (known: " + names +
                                 "); choose one with --style");
    }
    const StyleDecl& style = *found;
    for (const auto& [name, text] : options.params) {
        const ParamDecl* decl = findParam(style, name);
        if (!decl)
            throw std::runtime_error("--param: style '" + style.name + "' has no parameter '" + name + "'");
        ParamValue v;
        bool clamped = false;
        if (auto err = parseParamText(*decl, text, v, clamped)) throw std::runtime_error("--param: " + *err);
        if (clamped)
            std::fprintf(stderr, "easel: warning: --param %s=%s was clamped to its range\n", name.c_str(),
                         text.c_str());
        scene.stylization.params[name] = v;
    }
}

} // namespace easel::app
