#pragma once
// Where the app gets its scene from, and how command-line style overrides are applied to it.
#include "options.h"
#include "scene/scene.h"

namespace easel::app {

// The shipped style preset the bundled demo opens with (presets/styles/).
inline constexpr const char* kDemoStylePreset = "watercolor-default.json";

// The file at `path` (any supported format), or the bundled demo with kDemoStylePreset applied when `path`
// is empty.
// Throws std::runtime_error naming the file and the problem.
Scene openScene(const std::string& path);

// Applies --style and --param through the style declarations. Throws with a one-line reason (unknown
// style, unknown parameter, bad value); prints a warning when a value was clamped.
void applyOverrides(Scene& scene, const Options& options);

} // namespace easel::app
