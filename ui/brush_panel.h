#pragma once
// The PaintFX brush panel and its on-surface cursor. Edits go through the Editor (undoable).
#include "edit/editor.h"
#include "style/style.h"

#include <imgui.h>

namespace easel {

class BrushPanel {
  public:
    void draw(Editor& editor, const StyleDecl* style);
    bool active() const { return active_; }
    void toggle() { active_ = !active_; }
    void scaleRadius(Editor& editor, float factor);
    // The brush circle lying on the surface under the cursor, drawn over the viewport image.
    void drawCursor(Editor& editor, const ViewCamera& camera, glm::vec2 uv, ImVec2 origin, ImVec2 size);
    const std::string& message() const { return message_; }
    // Show the channel being painted over the shaded model (positive blue, negative red).
    bool overlay() const { return overlay_; }

  private:
    bool active_ = false;
    bool overlay_ = true;
    float floodValue_ = 1.0f;
    std::string message_;
};

} // namespace easel
