#pragma once
// The scene pass: rasterises the visible meshes into the framework's multiple render targets (colour,
// diffuse, specular, the four control maps, velocity, depth) with the bound framebuffer of the pass graph.
//
// Painterly materials draw with shaders/materials/painterly.frag, one program variant per define set
// (materialDefines + MAX_LIGHTS), compiled on first use. Shadow maps (one per shadow-casting directional or
// spot light, up to the light count) render first into the pass's own depth textures when a drawn material
// receives shadows. Opaque materials draw first, then transparent ones (blended, back to front), then
// proxies: only into the control maps (attachments 3..6), additively, depth-tested without depth writes.
#include "gpu/shader_library.h"
#include "render/mesh_cache.h"
#include "render/pass_graph.h"
#include "scene/camera_view.h"
#include "scene/scene.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace easel::render {

class ScenePass {
  public:
    ScenePass(gpu::ShaderLibrary& shaders, MeshCache& meshes);
    // Draws `scene` through `camera` into the bound outputs of size `extent`.
    void execute(const Scene& scene, const ViewCamera& camera, Extent extent);
    // Drops textures and previous-frame matrices (scene replaced).
    void invalidate();

    // Lights used per frame (the scene's first ones, in node order); part of the variant key (MAX_LIGHTS).
    void setMaxLights(int count);
    int maxLights() const { return maxLights_; }
    void setShadowMapSize(int size);
    int shadowMapSize() const { return shadowMapSize_; }
    // Shadow maps rendered by the last frame.
    int shadowMapsRendered() const { return shadowMapsRendered_; }

  private:
    struct LightData {
        LightType type = LightType::Directional;
        glm::vec4 position{0.0f}; // w = 0: unit direction toward the light; w = 1: position
        glm::vec3 color{0.0f};
        glm::vec4 spot{0.0f, 0.0f, -1.0f, -1.0f};  // axis, cos(outer)
        glm::vec4 params{0.0f, 1.0f, 0.0f, -1.0f}; // range, cos(inner), spot, shadow index
        bool castShadows = false;
        glm::mat4 shadowMatrix{1.0f};
        float shadowBias = 0.0f;
    };
    struct DrawItem {
        size_t node;
        const Primitive* primitive;
        const Material* material;
        std::vector<std::string> defines;
        float viewDepth;
    };

    // The stylization's scene-wide control offsets and NoiseFX (painterly programs).
    void setSceneControls(const gpu::Program& prog) const;
    const gpu::Texture2D* sceneTexture(int index);
    const gpu::Texture2D& fallbackTexture(int which); // 0 white, 1 flat normal
    std::vector<LightData> collectLights(const Scene& scene, const ViewCamera& camera,
                                         const std::vector<glm::mat4>& world) const;
    void renderShadowMaps(const Scene& scene, const std::vector<glm::mat4>& world,
                          std::vector<LightData>& lights, const std::vector<DrawItem>& items);
    const gpu::Program* setupProgram(const DrawItem& item, const ViewCamera& camera, Extent extent,
                                     const std::vector<LightData>& lights);
    void setMaterialUniforms(const gpu::Program& prog, const Material& mat, const Primitive& p,
                             const std::vector<std::string>& defines);
    void drawItem(const DrawItem& item, const gpu::Program& prog, const std::vector<glm::mat4>& world,
                  const glm::mat4& viewProj, std::map<size_t, glm::mat4>& currentMvp);

    gpu::ShaderLibrary& shaders_;
    MeshCache& meshes_;
    const Scene* scene_ = nullptr;
    float sceneNoiseScale_ = 1.0f; // 3 / the scene's bounding radius (scene-wide NoiseFX)
    std::map<int, gpu::Texture2D> textures_;
    std::map<size_t, glm::mat4> previousMvp_;  // per node, for velocity
    std::set<const gpu::Program*> configured_; // programs whose per-frame uniforms are set this frame
    int maxLights_ = 4;
    int shadowMapSize_ = 1024;
    int shadowMapsRendered_ = 0;
    std::vector<gpu::Texture2D> shadowMaps_;
    gpu::Framebuffer shadowFbo_;
    gpu::Texture2D dummyShadow_;
    gpu::Texture2D fallback_[2];
};

} // namespace easel::render
