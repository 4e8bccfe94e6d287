#include "gizmo_overlay.h"

#include <cmath>

namespace easel::ui {
namespace {

ImU32 axisColour(int axis, bool lit) {
    static const ImU32 base[3] = {IM_COL32(230, 60, 50, 255), IM_COL32(90, 200, 60, 255),
                                  IM_COL32(60, 110, 240, 255)};
    return lit ? IM_COL32(255, 230, 40, 255) : base[axis];
}

} // namespace

void drawGizmo(ImDrawList* dl, ImVec2 origin, ImVec2 size, const ViewCamera& camera, GizmoMode mode,
               const GizmoGeometry& g, GizmoHandle highlight) {
    auto screen = [&](glm::vec3 p) -> std::optional<ImVec2> {
        auto q = camera.project(p);
        if (!q) return std::nullopt;
        return ImVec2(origin.x + q->x * size.x, origin.y + q->y * size.y);
    };
    auto c = screen(g.origin);
    if (!c) return;
    dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
    for (int i = 0; i < 3; ++i) {
        const bool lit = highlight == static_cast<GizmoHandle>(static_cast<int>(GizmoHandle::X) + i);
        const ImU32 col = axisColour(i, lit);
        if (mode == GizmoMode::Rotate) {
            glm::vec3 u = std::abs(g.axes[i].x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            glm::vec3 e1 = glm::normalize(glm::cross(g.axes[i], u)), e2 = glm::cross(g.axes[i], e1);
            std::optional<ImVec2> prev;
            for (int k = 0; k <= 64; ++k) {
                float a = 6.2831853f * static_cast<float>(k) / 64.0f;
                auto p = screen(g.origin + g.length * (std::cos(a) * e1 + std::sin(a) * e2));
                if (prev && p) dl->AddLine(*prev, *p, col, lit ? 3.0f : 2.0f);
                prev = p;
            }
            continue;
        }
        auto tip = screen(g.origin + g.length * g.axes[i]);
        if (!tip) continue;
        dl->AddLine(*c, *tip, col, lit ? 3.5f : 2.5f);
        if (mode == GizmoMode::Move) {
            ImVec2 d(tip->x - c->x, tip->y - c->y);
            float l = std::sqrt(d.x * d.x + d.y * d.y);
            if (l > 1.0f) {
                ImVec2 n(d.x / l, d.y / l), side(-n.y * 6.0f, n.x * 6.0f);
                ImVec2 end(tip->x + n.x * 14.0f, tip->y + n.y * 14.0f);
                dl->AddTriangleFilled(ImVec2(tip->x + side.x, tip->y + side.y), end,
                                      ImVec2(tip->x - side.x, tip->y - side.y), col);
            }
        } else {
            dl->AddRectFilled(ImVec2(tip->x - 5, tip->y - 5), ImVec2(tip->x + 5, tip->y + 5), col);
        }
    }
    if (mode != GizmoMode::Rotate) {
        const float h = TransformGizmo::kCentrePixels;
        const bool lit = highlight == GizmoHandle::Centre;
        dl->AddRect(ImVec2(c->x - h, c->y - h), ImVec2(c->x + h, c->y + h),
                    lit ? IM_COL32(255, 230, 40, 255) : IM_COL32(235, 235, 235, 230), 0.0f, 0,
                    lit ? 3.0f : 2.0f);
    }
    dl->PopClipRect();
}

std::optional<GizmoMode> drawToolBar(GizmoMode current) {
    struct Tool {
        GizmoMode mode;
        const char* label;
        const char* tip;
    };
    static const Tool tools[] = {
        {GizmoMode::Select, "Select", "Select (Q): click an object; Shift or Ctrl adds to the selection"},
        {GizmoMode::Move, "Move",
         "Move (W): drag an arrow along its world axis, the square in the view plane"},
        {GizmoMode::Rotate, "Rotate", "Rotate (E): drag a ring to turn about that world axis"},
        {GizmoMode::Scale, "Scale",
         "Scale (R): drag a handle along the object's own axis, the square to scale "
         "uniformly (right grows)"},
    };
    std::optional<GizmoMode> picked;
    for (const Tool& t : tools) {
        const bool on = t.mode == current;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (ImGui::SmallButton(t.label)) picked = t.mode;
        if (on) ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", t.tip);
    }
    return picked;
}

} // namespace easel::ui
