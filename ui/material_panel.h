#pragma once
// The selection's material beyond its attributes: NoiseFX per control channel (under the active style's
// effect names) and material presets (browse with thumbnails, apply to the selection, save as a preset).
// Every edit goes through Editor::setMaterial: one undo step each.
#include "edit/editor.h"
#include "io/preset/preset_file.h"
#include "style/style.h"

#include <imgui.h>

#include <functional>
#include <optional>
#include <set>

namespace easel {

struct MaterialPanelHooks {
    std::function<ImTextureID(const std::string& pngPath)> thumbnail;
    // Renders a sphere with `material` to `pngPath`.
    std::function<void(const Material& material, const std::string& pngPath)> renderThumbnail;
};

class MaterialPanel {
  public:
    MaterialPanel()
        : library_(userPresetFolder(PresetType::Material), PresetType::Material,
                   shippedPresetFolder(PresetType::Material)) {}
    void drawNoise(Editor& editor, const StyleDecl* style, int material);
    // glTF emission: colour (emissiveFactor), strength (KHR_materials_emissive_strength) and the texture.
    void drawEmission(Editor& editor, int material);
    void drawPresets(Editor& editor, int material, const MaterialPanelHooks& hooks);

  private:
    PresetLibrary library_;
    std::optional<Material> before_; // the material when a slider drag began
    char name_[64] = "";
    char rename_[64] = "";
    std::string message_, pendingOverwrite_;
    std::set<std::string> tried_; // thumbnails already generated (or attempted) this session
};

} // namespace easel
