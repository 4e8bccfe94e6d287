#pragma once
// AOVs: render targets written as the parts of one multi-part OpenEXR. Each part is named after its target
// and holds channels "<target>.R", ".G", ".B", ".A" (as many as the target has): 32-bit float for float
// targets (negative values kept), half for 8-bit display targets.
#include "render/renderer.h"

#include <string>
#include <vector>

namespace easel::app {

// The targets to write: `requested` ("all" = every target of the graph) after `first` (the render's own
// target), without repeats. Throws naming an unknown target and listing the available ones.
std::vector<std::string> aovTargets(const render::PassGraph& graph, const std::string& first,
                                    const std::vector<std::string>& requested);

struct AovLayer {
    std::string name;
    TargetFormat format = TargetFormat::RGBA8;
    Image image; // read back as float RGBA
};
// Reads the targets back (on the thread that owns the GL context).
std::vector<AovLayer> readAovLayers(const render::Renderer& renderer,
                                    const std::vector<std::string>& targets);

// Writes the layers atomically to `path` (.exr); no GL. Throws std::runtime_error naming the file and
// problem.
void writeAovExr(const std::string& path, const std::vector<AovLayer>& layers);

} // namespace easel::app
