#pragma once
// Move, rotate and scale handles (W / E / R as in Maya; Q selects) for the selection. GL-free: the app draws
// geometry() and feeds the same pointer events the brush gets. A press on a handle starts a drag, motion
// previews the transform live (no history), the release makes the whole drag one undo step through
// Editor::setTransform, and Esc (cancel) restores the transform from before it.
//
// The handles sit at the selection's pivot (the mean of the world origins of the selected nodes that have no
// selected ancestor; one node's own origin) and a drag transforms every such node about it, as one undo
// step: a move displaces each by the same world vector, a rotation turns each about the pivot (position and
// orientation), a scale scales each and its distance from the pivot.
// Axes: move and rotate use world X / Y / Z; scale uses the node's own axes (world axes for several nodes,
// each node then scaling along its own axis of the same index). The centre handle moves in the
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
    // The nodes a drag transforms: the selected ones without a selected ancestor (none in Select mode).
    std::vector<int> targetNodes(const Editor& editor) const;
    // Where the handles are for these nodes, or nullopt when there are none or the pivot is behind the
    // camera.
    std::optional<GizmoGeometry> geometry(const Scene& scene, const std::vector<int>& nodes,
                                          const ViewCamera& camera) const;
    std::optional<GizmoGeometry> geometry(const Scene& scene, int node, const ViewCamera& camera) const {
        return geometry(scene, std::vector<int>{node}, camera);
    }
    // The handle under a viewport point (normalised, top left), nearest first.
    GizmoHandle hit(const Scene& scene, const std::vector<int>& nodes, const ViewCamera& camera,
                    glm::vec2 uv) const;
    GizmoHandle hit(const Scene& scene, int node, const ViewCamera& camera, glm::vec2 uv) const {
        return hit(scene, std::vector<int>{node}, camera, uv);
    }

    // One frame's pointer events. A press starts a drag only on a handle and when `mayStart` (the viewport
    // has the mouse). Returns whether the gizmo consumed any event (the press then does not select).
    bool feed(Editor& editor, const ViewCamera& camera, const std::vector<PointerEvent>& events,
              bool mayStart);
    bool dragging() const { return handle_ != GizmoHandle::None; }
    GizmoHandle activeHandle() const { return handle_; }
    // Esc: ends a drag and restores the transform from before it.
    void cancel(Editor& editor);
    // Forget a drag whose node no longer exists (the scene was replaced).
    void reset() { handle_ = GizmoHandle::None, nodes_.clear(), start_.clear(); }

    // The transforms a drag from `fromUv` to `toUv` gives the nodes (what feed previews), in their order;
    // exposed for tests.
    std::vector<Transform> dragged(const Scene& scene, const std::vector<int>& nodes,
                                   const ViewCamera& camera, GizmoHandle handle, glm::vec2 fromUv,
                                   glm::vec2 toUv) const;
    Transform dragged(const Scene& scene, int node, const ViewCamera& camera, GizmoHandle handle,
                      glm::vec2 fromUv, glm::vec2 toUv) const;

  private:
    GizmoHandle handle_ = GizmoHandle::None;
    std::vector<int> nodes_;
    std::vector<Transform> start_;
    glm::vec2 startUv_{0.0f};
    bool valid(const Scene& scene) const;
};

} // namespace easel
