#include "panels.h"

#include <iterator>

namespace easel::ui {

namespace {
struct Shortcut {
    const char* keys;
    const char* action;
};
// Maya habits where Maya has one.
constexpr Shortcut kShortcuts[] = {
    {"Alt + LMB drag", "orbit the view"},
    {"Alt + MMB drag", "pan"},
    {"Alt + RMB drag, wheel", "zoom (dolly)"},
    {"MMB drag (View > Middle-drag orbits)", "orbit as in Blender; Shift pans, Ctrl dollies"},
    {"Ctrl+B, Ctrl+1..9",
     "bookmark the view, go back to bookmark 1..9 (View > Bookmarks; saved with the scene)"},
    {"5 / 6 / 7 / 8", "viewport shading: the style / the framework alone / flat colour / control overlay"},
    {"F", "frame the selection (the whole scene when nothing is selected)"},
    {"Space", "play / pause the timeline"},
    {"Numpad 1 / 3 / 7 (Ctrl: opposite)", "front / right / top view (View > Standard views)"},
    {"Left drag in the viewport (select tool)", "marquee: select what the box touches (Shift/Ctrl adds)"},
    {"F2, double-click in the outliner", "rename the selected node"},
    {"Click / Shift+click", "select / add to the selection (empty space clears it)"},
    {"Outliner: Ctrl+click / Shift+click", "add or remove one node / select the rows from the last clicked"},
    {"B", "brush on or off (LMB paints the chosen channel)"},
    {"Q", "select tool (click picks, Shift/Ctrl+click adds)"},
    {"W / E / R", "move / rotate / scale handles on the selection, about its pivot (one undo step per drag)"},
    {"Esc", "cancel a handle drag or a brush stroke"},
    {"[  ]", "brush radius smaller / larger"},
    {"Esc (while painting)", "cancel the stroke"},
    {"Delete", "delete the selected nodes"},
    {"Ctrl+D", "duplicate the selected nodes"},
    {"Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y", "undo, redo"},
    {"Ctrl+N, Ctrl+O", "new scene, open a scene"},
    {"Ctrl+S, Ctrl+Shift+S", "save (asks where for a new or imported scene), save as"},
    {"Ctrl+Q", "quit (asks about unsaved changes)"},
    {"F1", "this list"},
};
} // namespace

void drawHelpWindow(bool& open, const std::string& docsFolder) {
    if (!open) return;
    ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
    ImGui::SetNextWindowSize(ImVec2(760, 620), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_FirstUseEver,
                            ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Keyboard shortcuts and help", &open, ImGuiWindowFlags_NoCollapse)) {
        if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
            for (const Shortcut& s : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(s.keys);
                ImGui::TableNextColumn();
                ImGui::TextWrapped("%s", s.action);
            }
            ImGui::EndTable();
        }
        ImGui::Separator();
        ImGui::TextWrapped(
            "Documentation (Markdown) is in %s: brush.md, materials.md, presets.md, scripting.md, "
            "watercolor.md, file-format.md, performance.md.",
            docsFolder.c_str());
        if (ImGui::Button("Close") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) open = false;
    }
    ImGui::End();
}

void drawWarningsWindow(bool& open, const std::string& file, const std::vector<std::string>& warnings) {
    if (!open) return;
    ImGui::SetNextWindowSize(ImVec2(640, 320), ImGuiCond_Appearing);
    const std::string title = "Import warnings (" + std::to_string(warnings.size()) + ")###warnings";
    if (ImGui::Begin(title.c_str(), &open)) {
        ImGui::TextDisabled("%s", file.empty() ? "(unsaved scene)" : file.c_str());
        if (warnings.empty()) ImGui::TextUnformatted("The scene loaded without warnings.");
        if (ImGui::BeginChild("list", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true)) {
            for (size_t i = 0; i < warnings.size(); ++i) {
                ImGui::PushID(static_cast<int>(i));
                ImGui::Bullet();
                ImGui::TextWrapped("%s", warnings[i].c_str());
                ImGui::PopID();
            }
        }
        ImGui::EndChild();
        if (ImGui::Button("Copy to clipboard")) {
            std::string all;
            for (const auto& w : warnings) all += w + "\n";
            ImGui::SetClipboardText(all.c_str());
        }
        ImGui::SameLine();
        if (ImGui::Button("Close") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) open = false;
    }
    ImGui::End();
}

} // namespace easel::ui
