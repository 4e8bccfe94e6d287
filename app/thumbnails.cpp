#include "thumbnails.h"

#include "io/image.h"
#include "render/renderer.h"
#include "scene/primitives.h"

namespace easel::app {
namespace {

void renderFramed(gpu::ShaderLibrary& shaders, const Scene& scene, const std::string& path) {
    render::Renderer r(shaders);
    OrbitCamera cam = framedCamera(scene);
    float radius = 1.0f;
    if (auto b = scene.bounds()) radius = glm::length(b->max - b->min) * 0.5f;
    r.render(scene, cam.view(100, 100, radius), {100, 100});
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
    Scene s;
    s.stylization = stylization;
    int n = addObject(s, "Sphere", makeSphere(1.0f, 48, 24), glm::vec3(1.0f), glm::vec3(0.0f));
    int mi = s.meshes[static_cast<size_t>(s.nodes[static_cast<size_t>(n)].mesh)].primitives[0].material;
    s.materials[static_cast<size_t>(mi)] = material;
    renderFramed(shaders, s, path);
}

} // namespace easel::app
