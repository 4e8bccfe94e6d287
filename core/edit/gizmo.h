#pragma once
// Move, rotate and scale handles (W / E / R as in Maya; Q selects) for the active node: the last selected
// one. GL-free: the app draws geometry() and feeds the same pointer events the brush gets. A press on a
// handle starts a drag, motion previews the transform live (no history), the release makes the whole drag
// one undo step through Editor::setTransform, and Esc (cancel) restores the transform from before it.
//
// Axes: move and rotate use world X / Y / Z; scale uses the node's own axes. The centre handle moves in the
// view plane (move) or scales uniformly (scale; drag right to grow). Rotation follows the cursor's angle
// around the handle's centre on screen, so it stays usable when a ring is seen edge-on.
#include "edit/editor.h"
#include "edit/pointer_stroke.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace easel {

enum class GizmoMode { Select, Move, Rotate, Scale };
enum class GizmoHandle { None, X, Y, Z, Centre };

const char* gizmoModeName(GizmoMode m);

struct GizmoGeometry {
    glm::vec3 origin{0.0f}; // the node's world position
    glm::vec3 axes[3];      // unit world directions of the X, Y, Z handles
    float length = 1.0f;    // world length of a handle (kHandlePixels on screen at the origin)
};

class TransformGizmo {
  public:
    static constexpr float kHandlePixels = 90.0f; // handle length on screen
    static constexpr float kPickPixels = 8.0f;    // how near the cursor must be to a handle
    static constexpr float kCentrePixels = 12.0f; // the centre square's half size

    GizmoMode mode = GizmoMode::Select;

    // The node the handles act on: the last selected one, or -1 (nothing selected, or Select mode).
    int targetNode(const Editor& editor) const;
    // Where the handles are, or nullopt when there is no target or its origin is behind the camera.
    std::optional<GizmoGeometry> geometry(const Scene& scene, int node, const ViewCamera& camera) const;
    // The handle under a viewport point (normalised, top left), nearest first.
    GizmoHandle hit(const Scene& scene, int node, const ViewCamera& camera, glm::vec2 uv) const;

    // One frame's pointer events. A press starts a drag only on a handle and when `mayStart` (the viewport
    // has the mouse). Returns whether the gizmo consumed any event (the press then does not select).
    bool feed(Editor& editor, const ViewCamera& camera, const std::vector<PointerEvent>& events,
              bool mayStart);
    bool dragging() const { return handle_ != GizmoHandle::None; }
    GizmoHandle activeHandle() const { return handle_; }
    // Esc: ends a drag and restores the transform from before it.
    void cancel(Editor& editor);
    // Forget a drag whose node no longer exists (the scene was replaced).
    void reset() { handle_ = GizmoHandle::None, node_ = -1; }

    // The transform a drag from `fromUv` to `toUv` gives (what feed previews); exposed for tests.
    Transform dragged(const Scene& scene, int node, const ViewCamera& camera, GizmoHandle handle,
                      glm::vec2 fromUv, glm::vec2 toUv) const;

  private:
    GizmoHandle handle_ = GizmoHandle::None;
    int node_ = -1;
    Transform start_;
    glm::vec2 startUv_{0.0f};
};

} // namespace easel
