#include "editor_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

namespace easel::app {

void EditorApp::handleViewportInput(ImVec2 origin, ImVec2 size) {
    ImGuiIO& io = ImGui::GetIO();
    bool hovered = ImGui::IsItemHovered();
    ImVec2 m = io.MousePos;
    glm::vec2 uv((m.x - origin.x) / std::max(size.x, 1.0f), (m.y - origin.y) / std::max(size.y, 1.0f));
    if (hovered && io.KeyAlt) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left))
            camera_.orbit(-io.MouseDelta.x * 0.01f, -io.MouseDelta.y * 0.01f);
        else if (ImGui::IsMouseDown(ImGuiMouseButton_Middle))
            camera_.pan(io.MouseDelta.x, io.MouseDelta.y, static_cast<int>(size.y));
        else if (ImGui::IsMouseDown(ImGuiMouseButton_Right))
            camera_.dolly((io.MouseDelta.x - io.MouseDelta.y) * 0.01f);
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) sceneDirty_ = true;
        return;
    }
    if (hovered && io.MouseWheel != 0.0f) camera_.dolly(io.MouseWheel * 0.15f), sceneDirty_ = true;
    ViewCamera cam = viewCamera(static_cast<int>(size.x), static_cast<int>(size.y));
    if (brushPanel_.active()) {
        // The brush: LMB paints; it yields to the UI (ImGui reports the item as hovered only when no window
        // covers it).
        if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
            editor_.beginStroke();
            painting_ = true;
        }
        if (painting_ && ImGui::IsMouseDown(ImGuiMouseButton_Left)) editor_.strokeTo(cam, uv);
        if (painting_ && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
            editor_.endStroke();
            painting_ = false;
        }
        if (hovered) brushPanel_.drawCursor(editor_, cam, uv, origin, size);
        return;
    }
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        // Click selects the object under the cursor (empty space clears the selection).
        std::vector<int> none;
        auto saved = editor_.selection();
        editor_.setSelection(none);
        auto hit = editor_.pick(cam.rayThrough(uv));
        if (hit) {
            std::vector<int> sel = io.KeyShift || io.KeyCtrl ? saved : std::vector<int>{};
            sel.push_back(hit->node);
            editor_.setSelection(sel);
        }
    }
}

void EditorApp::handleShortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    bool ctrl = io.KeyCtrl;
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) io.KeyShift ? editor_.redo() : editor_.undo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) editor_.redo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S)) io.KeyShift ? saveAs() : save();
    if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_F)) camera_ = framedCamera(scene_), sceneDirty_ = true;
    if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_B)) brushPanel_.toggle();
    if (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET)) brushPanel_.scaleRadius(editor_, 1.0f / 1.2f);
    if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET)) brushPanel_.scaleRadius(editor_, 1.2f);
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE) && editor_.inStroke()) editor_.cancelStroke(), painting_ = false;
}

} // namespace easel::app
