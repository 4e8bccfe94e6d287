#pragma once
// What a preset is and how a style preset applies: the look as every declared framework and style value
// (StylePreset), a material's kind, attributes, NoiseFX and texture slots (MaterialPreset). Reading and
// writing preset files, and applying a material preset (which loads its texture files), is io/preset_file.h.
#include "scene/material.h"
#include "scene/scene.h"
#include "style/param.h"
#include "style/style.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace easel {

// ---- Style presets ---------------------------------------------------------------------------------

struct StylePreset {
    std::string name;        // display name
    std::string description; // optional free text
    std::string style;       // a registered style (findStyle)
    // Every declared framework and style parameter (complete after loading; missing keys take the
    // default). A relative substrateTexture is resolved against the preset's folder when loaded and
    // written relative to it when saved (io/preset_file.h); "" = the procedural paper.
    ParamValues params;
    // Scene-wide control offsets and NoiseFX per channel (file section "controls", format version 2):
    // applied with the preset, they give its look on an unpainted scene.
    Stylization::Controls controls;
    friend bool operator==(const StylePreset&, const StylePreset&) = default;
};

// The declarations a style preset carries: every framework parameter, then the style's own.
std::vector<const ParamDecl*> stylePresetDecls(const StyleDecl& style);

// The current look as a preset: every declared parameter of the framework and the active style, with
// values from the stylization (defaults for those it does not set). Throws std::invalid_argument if the
// stylization's style is not registered.
StylePreset stylePresetFromStylization(const Stylization& stylization, const std::string& name);

// Switches the stylization to the preset's style, then sets every value: afterwards the stylization
// holds exactly the preset's non-default values. A substrate file that does not exist falls back to the
// procedural paper with a warning (returned). Throws std::invalid_argument for an unregistered style
// (presets from loadStylePreset never have one).
std::vector<std::string> applyStylePreset(const StylePreset& preset, Stylization& stylization);

// ---- Material presets ------------------------------------------------------------------------------

// Texture slots: painterly "albedo" (baseColorTexture), "normal" (normalTexture), "specular"
// (specularTexture); proxy "cookie" (cookieTexture).
std::vector<std::string> materialTextureSlots(MaterialKind kind);

// The material's texture reference for a slot name; nullptr for an unknown slot.
TextureRef* materialTextureSlot(Material& material, const std::string& slot);
const TextureRef* materialTextureSlot(const Material& material, const std::string& slot);

struct PresetTexture {
    std::string path;                   // absolute (resolved against the preset's folder when loaded)
    std::vector<unsigned char> encoded; // for saving a texture that has no file (embedded in a glTF)
    std::string mimeType;               // of `encoded`: "image/png" or "image/jpeg"
    friend bool operator==(const PresetTexture&, const PresetTexture&) = default;
};

struct MaterialPreset {
    std::string name;
    std::string description;
    MaterialKind kind = MaterialKind::Painterly;
    ParamValues params;                            // every declared attribute of the kind
    std::array<NoiseFx, 12> noise{};               // per control channel (ControlChannel::index())
    std::map<std::string, PresetTexture> textures; // by slot; slots not listed are left alone when applied
    friend bool operator==(const MaterialPreset&, const MaterialPreset&) = default;
};

} // namespace easel
