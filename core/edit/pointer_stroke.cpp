#include "edit/pointer_stroke.h"

namespace easel {

bool PointerStroke::feed(Editor& editor, const ViewCamera& camera, const std::vector<PointerEvent>& events,
                         bool mayStart) {
    bool used = false;
    if (painting_ && !editor.inStroke()) painting_ = false; // cancelled or ended elsewhere
    for (const PointerEvent& e : events) {
        switch (e.kind) {
        case PointerEvent::Kind::Press:
            if (!mayStart || painting_) break;
            editor.beginStroke();
            editor.strokeTo(camera, e.uv);
            painting_ = used = true;
            break;
        case PointerEvent::Kind::Move:
            if (!painting_) break;
            editor.strokeTo(camera, e.uv);
            used = true;
            break;
        case PointerEvent::Kind::Release:
            if (!painting_) break;
            editor.strokeTo(camera, e.uv); // the stroke ends where the button came up
            editor.endStroke();
            painting_ = false;
            used = true;
            break;
        }
    }
    return used;
}

} // namespace easel
