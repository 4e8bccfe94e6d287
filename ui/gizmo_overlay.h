#pragma once
// Draws the move / rotate / scale handles (edit/gizmo.h) over the viewport image, and the tool bar that
// picks the mode (Q W E R).
#include "edit/gizmo.h"

#include <imgui.h>

#include <optional>

namespace easel::ui {

// `origin`, `size`: the viewport image on screen. `highlight`: the handle being dragged or hovered.
void drawGizmo(ImDrawList* dl, ImVec2 origin, ImVec2 size, const ViewCamera& camera, GizmoMode mode,
               const GizmoGeometry& geometry, GizmoHandle highlight);

// The tool buttons (Select Q, Move W, Rotate E, Scale R) at the cursor; returns the mode picked, if any.
std::optional<GizmoMode> drawToolBar(GizmoMode current);

} // namespace easel::ui
