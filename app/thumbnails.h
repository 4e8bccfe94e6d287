#pragma once
// Preset thumbnails (100 x 100 PNG beside the preset), rendered by the app with its own renderer.
#include "gpu/shader_library.h"
#include "io/preset/preset_file.h"
#include "scene/scene.h"

#include <string>

namespace easel::app {

// The bundled demo scene with the preset applied, so that style presets compare on the same subject.
void renderStyleThumbnailFile(gpu::ShaderLibrary& shaders, const StylePreset& preset,
                              const std::string& path);
// A sphere with `material` under the given stylization.
void renderMaterialThumbnailFile(gpu::ShaderLibrary& shaders, const Stylization& stylization,
                                 const Material& material, const std::string& path);

} // namespace easel::app
