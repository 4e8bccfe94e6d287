#pragma once
// Brush strokes from raw pointer events. A slow frame (0.3-1 s on a software renderer) can hold a press,
// several motions and the release together; taking only the pointer's state at the frame's end would drop
// the end of the stroke. The app queues every event between frames and feeds them here in order: a press
// begins the stroke and dabs there, each motion dabs along the path (Editor::strokeTo spaces the dabs), and
// a release dabs up to its own point before it ends the stroke.
#include "edit/editor.h"

#include <glm/glm.hpp>

#include <vector>

namespace easel {

struct PointerEvent {
    enum class Kind { Press, Move, Release };
    Kind kind = Kind::Move;
    glm::vec2 uv{0.0f}; // normalised viewport coordinates, origin top left (may lie outside 0..1)
};

class PointerStroke {
  public:
    // Feeds one frame's events (the primary button only) in the order they happened. A press starts a
    // stroke only when `mayStart` (the viewport has the mouse, not a panel). Returns whether any event was
    // consumed by the brush.
    bool feed(Editor& editor, const ViewCamera& camera, const std::vector<PointerEvent>& events,
              bool mayStart);
    bool painting() const { return painting_; }
    // Forget a stroke the editor ended elsewhere (Esc cancelled it, the scene was replaced).
    void reset() { painting_ = false; }

  private:
    bool painting_ = false;
};

} // namespace easel
