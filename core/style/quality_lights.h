#pragma once
// A quality level applied to a scene (app/headless.cpp, the View menu).
#include "style/quality.h"

#include <algorithm>

namespace easel {

// Never fewer lights than the scene has: levels are measured on scenes with few lights, where dropping
// lights costs nothing measurable; elsewhere it would drop part of the look.
inline RenderQuality withSceneLights(RenderQuality q, int sceneLights) {
    q.maxLights = std::clamp(std::max(q.maxLights, sceneLights), 1, 16);
    return q;
}

} // namespace easel
