#include "material_panel.h"

#include "item_rects.h"

#include <algorithm>
#include <set>

namespace easel {

void MaterialPanel::drawNoise(Editor& editor, const StyleDecl* style, int index) {
    Scene& scene = editor.scene();
    if (index < 0 || static_cast<size_t>(index) >= scene.materials.size()) return;
    Material& live = scene.materials[static_cast<size_t>(index)];
    const char* spaces[] = {"2D (UV)", "3D (object)", "3D (world)"};
    for (int c = 0; c < kControlChannelCount; ++c) {
        ControlChannel ch = ControlChannel::fromIndex(c);
        std::string label = style ? effectLabel(*style, ch) : std::string(controlChannelName(ch));
        ImGui::PushID(c);
        NoiseFx n = live.noise[static_cast<size_t>(c)];
        bool toggled = ImGui::Checkbox(label.c_str(), &n.enabled);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(controlChannelName(ch)).c_str());
        int space = static_cast<int>(n.space);
        bool spaceChanged = false;
        bool drag = false, commit = false;
        if (n.enabled) {
            ImGui::SameLine();
            ImGui::SetNextItemWidth(110);
            spaceChanged = ImGui::Combo("##space", &space, spaces, 3);
            n.space = static_cast<NoiseSpace>(space);
            ImGui::Indent();
            drag |= ImGui::SliderFloat("scale", &n.scale, 0.01f, 20.0f, "%.3g", ImGuiSliderFlags_Logarithmic);
            commit |= ImGui::IsItemDeactivatedAfterEdit();
            drag |= ImGui::SliderFloat("intensity", &n.intensity, 0.0f, 2.0f);
            commit |= ImGui::IsItemDeactivatedAfterEdit();
            drag |= ImGui::SliderFloat("shift", &n.shift, -1.0f, 1.0f);
            commit |= ImGui::IsItemDeactivatedAfterEdit();
            ImGui::Unindent();
        }
        if (toggled || spaceChanged || commit) {
            // A switch (on/off, 2D/3D) selects another shader variant; only that one gets compiled.
            Material after = live;
            after.noise[static_cast<size_t>(c)] = n;
            if (before_) live = *before_, before_.reset();
            editor.setMaterial(index, after, "NoiseFX " + label);
        } else if (drag) {
            if (!before_) before_ = live;
            live.noise[static_cast<size_t>(c)] = n; // live preview; the history gets it when the drag ends
            editor.changes().markMaterial(index);
        }
        ImGui::PopID();
    }
}

void MaterialPanel::drawEmission(Editor& editor, int index) {
    Scene& scene = editor.scene();
    if (index < 0 || static_cast<size_t>(index) >= scene.materials.size()) return;
    Material& live = scene.materials[static_cast<size_t>(index)];
    glm::vec3 colour = live.emissiveFactor;
    float strength = live.emissiveStrength;
    bool drag = ImGui::ColorEdit3("Emissive", &colour.x, ImGuiColorEditFlags_Float);
    bool commit = ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Light of the surface's own (glTF emissiveFactor), added after shading: it shows "
                          "in shadow too");
    drag |= ImGui::DragFloat("Emissive strength", &strength, 0.05f, 0.0f, 100.0f, "%.2f");
    commit |= ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("KHR_materials_emissive_strength: multiplies the colour");
    const TextureRef& t = live.emissiveTexture;
    if (t.texture >= 0 && static_cast<size_t>(t.texture) < scene.textures.size()) {
        const Texture& tex = scene.textures[static_cast<size_t>(t.texture)];
        ImGui::TextDisabled("Emissive texture: %s (%d x %d, TEXCOORD_%d)",
                            tex.name.empty() ? tex.uri.c_str() : tex.name.c_str(), tex.width, tex.height,
                            t.texCoord);
    }
    if (drag) {
        if (!before_) before_ = live;
        live.emissiveFactor = glm::max(colour, glm::vec3(0.0f));
        live.emissiveStrength = std::max(strength, 0.0f);
        editor.changes().markMaterial(index); // live preview; one undo step when the drag ends
    }
    if (commit && before_) {
        Material after = live;
        live = *before_, before_.reset();
        editor.setMaterial(index, after, "Emission");
    }
}

void MaterialPanel::drawPresets(Editor& editor, int index, const MaterialPanelHooks& hooks) {
    Scene& scene = editor.scene();
    if (index < 0 || static_cast<size_t>(index) >= scene.materials.size()) return;
    // Every material of the selection takes the preset.
    auto apply = [&](const std::string& id) {
        auto loaded = library_.loadMaterial(id);
        if (!loaded.preset) {
            message_ = loaded.error;
            return;
        }
        std::set<int> materials;
        for (const auto& t : editor.selectedPrimitives())
            materials.insert(scene.meshes[static_cast<size_t>(t.mesh)]
                                 .primitives[static_cast<size_t>(t.primitive)]
                                 .material);
        if (materials.empty()) materials.insert(index);
        for (int m : materials) {
            if (m < 0 || static_cast<size_t>(m) >= scene.materials.size()) continue;
            Material copy = scene.materials[static_cast<size_t>(m)];
            auto warnings = applyMaterialPreset(*loaded.preset, copy, scene.textures);
            editor.setMaterial(m, copy, "Apply material preset " + loaded.preset->name);
            message_ =
                "Applied " + loaded.preset->name + (warnings.empty() ? "" : " (" + warnings.front() + ")");
        }
    };
    ImGui::TextDisabled("Click a preset to apply it. Yours are saved in %s", library_.folder().c_str());
    const float cell = 64.0f;
    int columns = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / (cell + 12.0f)));
    int col = 0;
    for (const auto& e : library_.entries()) {
        // Missing thumbnails are queued on first view; the app renders them one per frame (with progress
        // and Cancel) and caches them beside the preset.
        if (!e.hasThumbnail && e.error.empty() && hooks.renderThumbnail && !tried_.count(e.id)) {
            tried_.insert(e.id);
            auto loaded = library_.loadMaterial(e.id);
            if (loaded.preset) {
                Material m;
                std::vector<Texture> textures;
                applyMaterialPreset(*loaded.preset, m, textures);
                hooks.renderThumbnail(m, e.thumbnail);
            }
        }
        ImGui::PushID(e.id.c_str());
        ImTextureID tex = (e.hasThumbnail || tried_.count(e.id)) && hooks.thumbnail
                              ? hooks.thumbnail(e.thumbnail)
                              : ImTextureID{};
        bool clicked = tex ? ImGui::ImageButton(tex, ImVec2(cell, cell))
                           : ImGui::Button(e.name.c_str(), ImVec2(cell + 8, cell + 8));
        ui::noteItem("material-preset/" + e.name);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s [%s]%s\nclick: apply to the selection (Ctrl+Z undoes it)\nright-click: "
                              "re-render, rename, "
                              "delete",
                              e.name.c_str(), e.style.c_str(), e.readOnly ? " (shipped)" : " (yours)");
        if (clicked) apply(e.id);
        if (ImGui::BeginPopupContextItem("ctx")) {
            if (e.readOnly) ImGui::TextDisabled("shipped, read-only: save a copy to change it");
            ImGui::BeginDisabled(e.readOnly);
            if (ImGui::MenuItem("Re-render thumbnail") && hooks.renderThumbnail) {
                auto loaded = library_.loadMaterial(e.id);
                if (loaded.preset) {
                    Material m;
                    std::vector<Texture> textures;
                    applyMaterialPreset(*loaded.preset, m, textures);
                    hooks.renderThumbnail(m, e.thumbnail);
                }
            }
            const std::string id = e.id, name = e.name; // `e` dies when the library is rescanned
            bool changed = false;
            ImGui::SetNextItemWidth(140);
            if (ImGui::InputTextWithHint("##rename", "rename to (Enter)", rename_, sizeof rename_,
                                         ImGuiInputTextFlags_EnterReturnsTrue) &&
                rename_[0]) {
                auto r = library_.rename(id, rename_);
                message_ = r.ok() ? "Renamed " + name + " to " + std::string(rename_) : r.message;
                changed = true;
                ImGui::CloseCurrentPopup();
            }
            if (!changed && ImGui::MenuItem("Delete")) {
                auto r = library_.remove(id);
                message_ = r.ok() ? "Deleted " + name : r.message;
                changed = true;
            }
            ImGui::EndDisabled();
            ImGui::EndPopup();
            if (changed) {
                ImGui::PopID();
                break; // the entries were rescanned: the grid is drawn again next frame
            }
        }
        ImGui::PopID();
        if (++col < columns)
            ImGui::SameLine();
        else
            col = 0;
    }
    if (col != 0) ImGui::NewLine();
    ImGui::SetNextItemWidth(150);
    ImGui::InputTextWithHint("##mname", "preset name", name_, sizeof name_);
    ImGui::SameLine();
    auto save = [&](bool overwrite) {
        const Material& m = scene.materials[static_cast<size_t>(index)];
        MaterialPreset p = materialPresetFromMaterial(m, scene.textures, name_, library_.folder());
        auto r = library_.save(p, overwrite);
        if (r.status == PresetStatus::Exists) {
            pendingOverwrite_ = name_;
            ImGui::OpenPopup("overwrite material");
            return;
        }
        message_ = r.ok() ? "Saved " + std::string(name_) : r.message;
        if (r.ok() && hooks.renderThumbnail) {
            hooks.renderThumbnail(m, presetThumbnailPath(r.path));
            library_.refresh();
        }
    };
    if (ImGui::Button("Save as preset") && name_[0]) save(false);
    if (ImGui::BeginPopup("overwrite material")) {
        ImGui::Text("Overwrite the preset '%s'?", pendingOverwrite_.c_str());
        if (ImGui::Button("Overwrite")) save(true), ImGui::CloseCurrentPopup();
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
}

} // namespace easel
