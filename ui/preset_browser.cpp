#include "preset_browser.h"

#include "item_rects.h"

#include "style/style.h"

#include <algorithm>

namespace easel {
namespace {
std::string joinWarnings(const std::vector<std::string>& w) {
    std::string s;
    for (const auto& x : w) s += (s.empty() ? "" : "\n") + x;
    return s;
}
} // namespace

void PresetBrowser::draw(Editor& editor, const PresetBrowserHooks& hooks) {
    ImGui::SetNextItemWidth(140);
    ImGui::InputTextWithHint("##filter", "filter by name", filter_, sizeof filter_);
    ImGui::SameLine();
    std::vector<std::string> styles = {"all styles"};
    for (const auto& s : styleDecls()) styles.push_back(s.name);
    ImGui::SetNextItemWidth(120);
    if (ImGui::BeginCombo("##style", styles[static_cast<size_t>(styleFilter_)].c_str())) {
        for (size_t i = 0; i < styles.size(); ++i)
            if (ImGui::Selectable(styles[i].c_str(), static_cast<int>(i) == styleFilter_))
                styleFilter_ = static_cast<int>(i);
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("Rescan")) library_.refresh();
    ImGui::TextDisabled("Click a preset to apply it. Yours are saved in %s", library_.folder().c_str());

    auto entries =
        library_.filter(filter_, styleFilter_ == 0 ? "" : styles[static_cast<size_t>(styleFilter_)]);
    const float cell = 104.0f;
    int columns = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / (cell + 8.0f)));
    ImGui::BeginChild("grid", ImVec2(0, 300), true);
    int col = 0;
    for (const auto& e : entries) {
        ImGui::PushID(e.id.c_str());
        ImGui::BeginGroup();
        ImTextureID tex = e.hasThumbnail && hooks.thumbnail ? hooks.thumbnail(e.thumbnail) : ImTextureID{};
        bool clicked =
            tex ? ImGui::ImageButton(tex, ImVec2(cell - 8, cell - 8))
                : ImGui::Button(e.error.empty() ? "(no thumbnail)" : "(refused)", ImVec2(cell, cell));
        ui::noteItem("preset/" + e.name);
        // One behaviour for style and material presets: a click applies (one undo step) and selects.
        if (clicked) {
            selected_ = e.id;
            auto loaded = library_.loadStyle(e.id);
            if (!loaded.preset)
                message_ = loaded.error;
            else {
                std::vector<std::string> warnings = loaded.warnings;
                auto err = editor.applyStylePreset(*loaded.preset, &warnings);
                message_ =
                    err ? *err
                        : "Applied " + e.name + (warnings.empty() ? "" : ":\n" + joinWarnings(warnings));
            }
        }
        if (ImGui::IsItemHovered()) {
            std::string tip = e.name + " [" + e.style + "]" + (e.readOnly ? " (shipped)" : " (yours)");
            if (!e.error.empty())
                tip += "\n" + e.error;
            else if (e.warnings)
                tip += "\n" + std::to_string(e.warnings) + " warnings";
            ImGui::SetTooltip("%s\nclick: apply (Ctrl+Z undoes it)", tip.c_str());
        }
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + cell);
        ImGui::TextColored(e.id == selected_ ? ImVec4(1, 0.85f, 0.3f, 1) : ImVec4(1, 1, 1, 1), "%s",
                           e.name.c_str());
        ImGui::PopTextWrapPos();
        ImGui::EndGroup();
        ImGui::PopID();
        if (++col < columns)
            ImGui::SameLine();
        else
            col = 0;
    }
    ImGui::EndChild();

    const PresetEntry* sel = selected_.empty() ? nullptr : library_.find(selected_);
    if (sel) {
        ImGui::Text("Selected: %s", sel->name.c_str());
        if (ImGui::Button("Apply")) {
            auto loaded = library_.loadStyle(sel->id);
            if (!loaded.preset)
                message_ = loaded.error;
            else {
                std::vector<std::string> warnings = loaded.warnings;
                auto err = editor.applyStylePreset(*loaded.preset, &warnings);
                message_ = err ? *err : "Applied " + sel->name;
            }
        }
        if (sel->readOnly) {
            ImGui::SameLine();
            ImGui::TextDisabled("(shipped, read-only: save a copy to change it)");
        }
        ImGui::BeginDisabled(sel->readOnly);
        ImGui::SameLine();
        if (ImGui::Button("Re-render thumbnail") && hooks.renderThumbnail) {
            auto loaded = library_.loadStyle(sel->id);
            if (loaded.preset) {
                hooks.renderThumbnail(*loaded.preset, sel->thumbnail);
                library_.refresh();
            } else {
                message_ = loaded.error;
            }
        }
        ImGui::SameLine();
        if (ImGui::Button("Delete")) ImGui::OpenPopup("confirm delete");
        if (ImGui::BeginPopup("confirm delete")) {
            ImGui::Text("Delete preset '%s'?", sel->name.c_str());
            if (ImGui::Button("Delete")) {
                const std::string name = sel->name; // the entry goes when the library is rescanned
                auto r = library_.remove(sel->id);
                message_ = r.ok() ? "Deleted " + name : r.message;
                selected_.clear();
                sel = nullptr; // the library was rescanned
                ImGui::CloseCurrentPopup();
            }
            ImGui::EndPopup();
        }
        if (sel) {
            ImGui::SetNextItemWidth(160);
            ImGui::InputTextWithHint("##rename", "new name", renameTo_, sizeof renameTo_);
            ImGui::SameLine();
            if (ImGui::Button("Rename") && renameTo_[0]) {
                auto r = library_.rename(selected_, renameTo_);
                message_ = r.message;
                if (r.status == PresetStatus::Ok) selected_ = presetIdForName(renameTo_);
            }
        }
        ImGui::EndDisabled();
    }
    ImGui::Separator();
    ImGui::SetNextItemWidth(160);
    ImGui::InputTextWithHint("##newname", "preset name", newName_, sizeof newName_);
    ImGui::SameLine();
    auto saveCurrent = [&](bool overwrite) {
        StylePreset p = stylePresetFromStylization(editor.scene().stylization, newName_);
        auto r = library_.save(p, overwrite);
        if (r.status == PresetStatus::Exists) {
            pendingOverwrite_ = newName_;
            ImGui::OpenPopup("confirm overwrite");
            return;
        }
        message_ = r.message.empty() ? "Saved " + std::string(newName_) : r.message;
        if (r.status == PresetStatus::Ok && hooks.renderThumbnail) {
            hooks.renderThumbnail(p, presetThumbnailPath(library_.pathFor(presetIdForName(newName_))));
            library_.refresh();
        }
    };
    if (ImGui::Button("Save current look") && newName_[0]) saveCurrent(false);
    if (ImGui::BeginPopup("confirm overwrite")) {
        ImGui::Text("A preset named '%s' exists. Overwrite it?", pendingOverwrite_.c_str());
        if (ImGui::Button("Overwrite")) {
            saveCurrent(true);
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
}

} // namespace easel
