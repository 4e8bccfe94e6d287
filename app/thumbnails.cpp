#include "thumbnails.h"

#include "io/image.h"
#include "render/renderer.h"
#include "scene/primitives.h"

namespace easel::app {
namespace {

constexpr int kThumbnailSize = 100;

void renderFramed(gpu::ShaderLibrary& shaders, const Scene& scene, const std::string& path) {
    render::Renderer r(shaders);
    OrbitCamera cam = framedCamera(scene);
    float radius = 1.0f;
    if (auto b = scene.bounds()) radius = glm::length(b->max - b->min) * 0.5f;
    r.render(scene, cam.view(kThumbnailSize, kThumbnailSize, radius), {kThumbnailSize, kThumbnailSize});
    writeImage(path, r.readTarget("output"));
}

} // namespace

void renderStyleThumbnailFile(gpu::ShaderLibrary& shaders, const StylePreset& preset,
                              const std::string& path) {
    Scene demo = makeDemoScene();
    applyStylePreset(preset, demo.stylization);
    renderFramed(shaders, demo, path);
}

void renderMaterialThumbnailFile(gpu::ShaderLibrary& shaders, const Stylization& stylization,
                                 const Material& material, const std::string& path) {
    const Scene s = makeMaterialPreviewScene(stylization, material);
    render::Renderer r(shaders);
    const auto cam = firstSceneCamera(s, kThumbnailSize, kThumbnailSize);
    // Two frames: the second has the previous frame's depth and velocity, as every render from the app.
    for (int i = 0; i < 2; ++i) r.render(s, *cam, {kThumbnailSize, kThumbnailSize});
    writeImage(path, r.readTarget("output"));
}

} // namespace easel::app
