#pragma once
// The scene pass: rasterises the visible meshes into the framework's multiple render targets (colour,
// diffuse, specular, the four control maps, velocity, depth) with the bound framebuffer of the pass graph.
#include "gpu/shader_library.h"
#include "render/mesh_cache.h"
#include "render/pass_graph.h"
#include "scene/camera_view.h"
#include "scene/scene.h"

#include <map>

namespace easel::render {

class ScenePass {
  public:
    ScenePass(gpu::ShaderLibrary& shaders, MeshCache& meshes);
    // Draws `scene` through `camera` into the bound outputs of size `extent`.
    void execute(const Scene& scene, const ViewCamera& camera, Extent extent);
    // Drops textures and previous-frame matrices (scene replaced).
    void invalidate();

  private:
    const gpu::Texture2D* sceneTexture(int index);

    gpu::ShaderLibrary& shaders_;
    MeshCache& meshes_;
    const Scene* scene_ = nullptr;
    std::map<int, gpu::Texture2D> textures_;
    std::map<size_t, glm::mat4> previousMvp_; // per node, for velocity
};

} // namespace easel::render
