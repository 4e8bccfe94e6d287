#include "editor_window.h"

#include "paint/hit.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

namespace easel::app {

namespace {
EditorApp* appOf(GLFWwindow* w) {
    return static_cast<EditorApp*>(glfwGetWindowUserPointer(w));
}
} // namespace

void EditorApp::installInputCallbacks() {
    // Installed before ImGui's backend, which chains to the mouse-button callback it finds.
    glfwSetWindowUserPointer(window_.window(), this);
    glfwSetCursorPosCallback(window_.window(), [](GLFWwindow* w, double x, double y) {
        EditorApp* app = appOf(w);
        app->pointerX_ = x, app->pointerY_ = y, app->pointerSeen_ = true;
        app->queuePointer(PointerEvent::Kind::Move, x, y);
    });
    glfwSetMouseButtonCallback(window_.window(), [](GLFWwindow* w, int button, int action, int) {
        if (button != GLFW_MOUSE_BUTTON_LEFT) return;
        // A button event happens where the last motion event left the cursor: the pointer's position now
        // (glfwGetCursorPos asks the server) may already be far on if the frame was slow.
        EditorApp* app = appOf(w);
        if (!app->pointerSeen_)
            glfwGetCursorPos(w, &app->pointerX_, &app->pointerY_), app->pointerSeen_ = true;
        app->queuePointer(action == GLFW_PRESS ? PointerEvent::Kind::Press : PointerEvent::Kind::Release,
                          app->pointerX_, app->pointerY_);
    });
    glfwSetKeyCallback(window_.window(), [](GLFWwindow* w, int key, int, int action, int mods) {
        // Every press, with its modifiers: a key pressed and released between two slow frames never shows
        // as held to ImGui, which samples the keyboard once a frame.
        if (action == GLFW_PRESS) appOf(w)->keyTaps_.push_back({key, mods});
    });
    glfwSetWindowCloseCallback(window_.window(), [](GLFWwindow* w) {
        // Never close with unsaved work: the frame loop asks Save / Discard / Cancel first.
        glfwSetWindowShouldClose(w, GLFW_FALSE);
        appOf(w)->closeRequested_ = true;
    });
}

void EditorApp::queuePointer(PointerEvent::Kind kind, double x, double y) {
    constexpr size_t kMaxQueued = 100000; // a frame that stalls for minutes keeps the newest events
    if (pointerQueue_.size() >= kMaxQueued) pointerQueue_.erase(pointerQueue_.begin());
    pointerQueue_.push_back({kind, x, y});
}

std::vector<PointerEvent> EditorApp::viewportPointerEvents() const {
    std::vector<PointerEvent> out;
    out.reserve(pointerQueue_.size());
    const float w = std::max(viewportSize_.x, 1.0f), h = std::max(viewportSize_.y, 1.0f);
    for (const RawPointer& e : pointerQueue_)
        out.push_back({e.kind, glm::vec2((static_cast<float>(e.x) - viewportOrigin_.x) / w,
                                         (static_cast<float>(e.y) - viewportOrigin_.y) / h)});
    return out;
}

void EditorApp::handleViewportInput(ImVec2 origin, ImVec2 size) {
    ImGuiIO& io = ImGui::GetIO();
    bool hovered = ImGui::IsItemHovered();
    ImVec2 m = io.MousePos;
    glm::vec2 uv((m.x - origin.x) / std::max(size.x, 1.0f), (m.y - origin.y) / std::max(size.y, 1.0f));
    // The tool changed while the button was down (B, W/E/R, the brush's checkbox): what the old tool was
    // doing ends here, since its release will never reach it. A stroke keeps what it painted (one undo
    // step, as a release would make); a handle drag is cancelled, as Esc does.
    if (!brushPanel_.active() && (painting_ || editor_.inStroke())) {
        if (editor_.inStroke()) editor_.endStroke();
        pointerStroke_.reset();
        painting_ = false;
    }
    if (brushPanel_.active() && gizmo_.dragging()) gizmo_.cancel(editor_), sceneDirty_ = true;
    if (hovered && (io.KeyAlt || io.MouseWheel != 0.0f) && lookThrough_ >= 0) leaveLookThrough();
    if (hovered && io.KeyAlt) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left))
            orbitView(-io.MouseDelta.x * 0.01f, -io.MouseDelta.y * 0.01f);
        else if (ImGui::IsMouseDown(ImGuiMouseButton_Middle))
            camera_.pan(io.MouseDelta.x, io.MouseDelta.y, static_cast<int>(size.y));
        else if (ImGui::IsMouseDown(ImGuiMouseButton_Right))
            camera_.dolly((io.MouseDelta.x - io.MouseDelta.y) * 0.01f);
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) sceneDirty_ = true;
        return;
    }
    if (hovered && settings_.middleDragOrbits && ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
        // Blender's navigation: middle-drag orbits, Shift pans, Ctrl dollies.
        if (lookThrough_ >= 0) leaveLookThrough();
        if (io.KeyShift)
            camera_.pan(io.MouseDelta.x, io.MouseDelta.y, static_cast<int>(size.y));
        else if (io.KeyCtrl)
            camera_.dolly(-io.MouseDelta.y * 0.01f);
        else
            orbitView(-io.MouseDelta.x * 0.01f, -io.MouseDelta.y * 0.01f);
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) sceneDirty_ = true;
        return;
    }
    if (hovered && io.MouseWheel != 0.0f) camera_.dolly(io.MouseWheel * 0.15f), sceneDirty_ = true;
    ViewCamera cam = viewCamera(static_cast<int>(size.x), static_cast<int>(size.y));
    if (brushPanel_.active()) {
        // The brush: LMB paints; it yields to the UI (ImGui reports the item as hovered only when no window
        // covers it). Every queued event is fed in order, so the stroke ends at the release point.
        pointerStroke_.feed(editor_, cam, viewportPointerEvents(), hovered);
        painting_ = pointerStroke_.painting();
        if (hovered) brushPanel_.drawCursor(editor_, cam, uv, origin, size);
        // With a selection the brush paints only the selected objects: say so over an unselected one rather
        // than leaving the artist to wonder why nothing happens.
        const auto& sel = editor_.selection();
        if (hovered && !sel.empty() && !painting_) {
            auto under = hitTest(scene_, editor_.index(), cam.rayThrough(uv));
            if (under && !std::binary_search(sel.begin(), sel.end(), under->node))
                ImGui::SetTooltip("%s is not selected: the brush paints only the selection.\n"
                                  "Select it (brush off, click), or click empty space to paint anything.",
                                  scene_.nodes[static_cast<size_t>(under->node)].name.c_str());
        }
        return;
    }
    gizmoHover_ = GizmoHandle::None;
    if (gizmo_.mode != GizmoMode::Select) {
        // The handles take a press on them (and the drag that follows) before selection does; the same
        // queued events as the brush, so a slow frame ends the drag at the release point.
        const bool used = gizmo_.feed(editor_, cam, viewportPointerEvents(), hovered);
        if (used) sceneDirty_ = true;
        if (gizmo_.dragging())
            gizmoHover_ = gizmo_.activeHandle();
        else if (hovered)
            gizmoHover_ = gizmo_.hit(scene_, gizmo_.targetNodes(editor_), cam, uv);
        if (used || gizmo_.dragging()) return;
    }
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        // Click selects the object under the cursor (empty space clears the selection).
        std::vector<int> none;
        auto saved = editor_.selection();
        editor_.setSelection(none);
        auto hit = editor_.pick(cam.rayThrough(uv));
        const bool add = io.KeyShift || io.KeyCtrl;
        if (hit) {
            std::vector<int> sel = add ? saved : std::vector<int>{};
            sel.push_back(hit->node);
            editor_.setSelection(sel);
        }
        // A drag from here draws a marquee instead: what it touches is selected on release.
        marquee_ = Marquee{true, false, add, uv, std::move(saved)};
    }
    if (marquee_.armed) {
        const glm::vec2 px = (uv - marquee_.from) * glm::vec2(size.x, size.y);
        if (glm::length(px) > 5.0f) marquee_.dragging = true;
        if (marquee_.dragging) {
            const ImVec2 a(origin.x + marquee_.from.x * size.x, origin.y + marquee_.from.y * size.y),
                b(origin.x + uv.x * size.x, origin.y + uv.y * size.y);
            ImDrawList* dl = ImGui::GetWindowDrawList();
            dl->AddRectFilled(a, b, IM_COL32(255, 160, 60, 40));
            dl->AddRect(a, b, IM_COL32(255, 160, 60, 220));
        }
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            if (marquee_.dragging) {
                std::vector<int> sel = marquee_.add ? marquee_.before : std::vector<int>{};
                for (int n : nodesInRect(scene_, cam, marquee_.from, uv, showProxies_)) sel.push_back(n);
                editor_.setSelection(sel);
            }
            marquee_ = Marquee{};
        }
    }
}

void EditorApp::orbitView(float dx, float dy) {
    if (dx == 0.0f && dy == 0.0f) return;
    camera_.orbit(dx, dy);
    if (standardOrtho_) camera_.orthographic = standardOrtho_ = false; // a standard view's orthographic ends
}

void EditorApp::setTool(GizmoMode mode) {
    if (gizmo_.dragging()) gizmo_.cancel(editor_);
    gizmo_.mode = mode;
    if (mode != GizmoMode::Select && brushPanel_.active()) brushPanel_.toggle(); // one tool at a time
    presentDirty_ = true;
}

void EditorApp::handleShortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    // Typing, or a dialog open (file browser, unsaved changes, loading): the keys are the dialog's, and the
    // scene behind it must not change under it.
    if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
    // A key pressed in this frame, or tapped (down and up) since the last one, with the modifiers it was
    // pressed with: a quick shortcut on a slow frame is not lost.
    struct Press {
        bool hit = false, ctrl = false, shift = false;
    };
    auto key = [&](int k) {
        if (ImGui::IsKeyPressed(k)) return Press{true, io.KeyCtrl, io.KeyShift};
        for (const KeyTap& t : keyTaps_)
            if (t.key == k)
                return Press{true, (t.mods & GLFW_MOD_CONTROL) != 0, (t.mods & GLFW_MOD_SHIFT) != 0};
        return Press{};
    };
    auto plain = [&](int k) {
        const Press p = key(k);
        return p.hit && !p.ctrl;
    };
    auto withCtrl = [&](int k) {
        const Press p = key(k);
        return p.hit && p.ctrl;
    };
    if (const Press z = key(GLFW_KEY_Z); z.hit && z.ctrl) z.shift ? editor_.redo() : editor_.undo();
    if (withCtrl(GLFW_KEY_Y)) editor_.redo();
    if (const Press s = key(GLFW_KEY_S); s.hit && s.ctrl) s.shift ? saveAs() : save();
    if (withCtrl(GLFW_KEY_O)) requestDiscard([this] { showOpenBrowser(); });
    if (withCtrl(GLFW_KEY_N)) requestDiscard([this] { newScene(); });
    if (withCtrl(GLFW_KEY_Q)) requestQuit();
    if (key(GLFW_KEY_F1).hit) showHelp_ = !showHelp_;
    if (key(GLFW_KEY_F12).hit) openRenderDialog();
    if (plain(GLFW_KEY_F)) frameNodes(editor_.selection());
    if (key(GLFW_KEY_F2).hit && editor_.selection().size() == 1) renameRequested_ = true;
    if (plain(GLFW_KEY_SPACE)) timeline_.togglePlay(); // play / pause, as in Blender
    // Not while a handle drag or a stroke holds a node: deleting or duplicating renumbers the nodes.
    const bool holding = gizmo_.dragging() || editor_.inStroke();
    if (!holding && key(GLFW_KEY_DELETE).hit && !editor_.selection().empty()) {
        if (auto err = editor_.deleteNodes(editor_.selection())) setMessage(*err);
    }
    if (!holding && withCtrl(GLFW_KEY_D) && !editor_.selection().empty()) {
        if (auto err = editor_.duplicateNodes(editor_.selection())) setMessage(*err);
    }
    if (plain(GLFW_KEY_B)) brushPanel_.toggle();
    if (withCtrl(GLFW_KEY_B)) addBookmark();
    for (int k = 1; k <= 9; ++k)
        if (withCtrl(GLFW_KEY_0 + k)) goToBookmark(static_cast<size_t>(k - 1));
    // Viewport shading, as Maya's number keys: 5 the style, 6 the framework alone, 7 flat colour, 8 the
    // control overlay.
    for (int k = 5; k <= 8; ++k)
        if (plain(GLFW_KEY_0 + k)) setShading(static_cast<Shading>(k - 5));
    // Standard views, as Blender's numpad: 1 front, 3 right, 7 top; with Ctrl the opposite side.
    for (auto [k, view] : {std::pair{GLFW_KEY_KP_1, 0}, {GLFW_KEY_KP_3, 1}, {GLFW_KEY_KP_7, 2}})
        if (const Press p = key(k); p.hit) setStandardView(view, p.ctrl);
    if (plain(GLFW_KEY_Q)) setTool(GizmoMode::Select);
    if (plain(GLFW_KEY_W)) setTool(GizmoMode::Move);
    if (plain(GLFW_KEY_E)) setTool(GizmoMode::Rotate);
    if (plain(GLFW_KEY_R)) setTool(GizmoMode::Scale);
    const bool escape = key(GLFW_KEY_ESCAPE).hit;
    if (escape && gizmo_.dragging()) gizmo_.cancel(editor_), sceneDirty_ = true;
    if (key(GLFW_KEY_LEFT_BRACKET).hit) brushPanel_.scaleRadius(editor_, 1.0f / 1.2f);
    if (key(GLFW_KEY_RIGHT_BRACKET).hit) brushPanel_.scaleRadius(editor_, 1.2f);
    if (escape && editor_.inStroke()) editor_.cancelStroke(), pointerStroke_.reset(), painting_ = false;
}

} // namespace easel::app
