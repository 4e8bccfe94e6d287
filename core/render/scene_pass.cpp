#include "render/scene_pass.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>

namespace easel::render {

ScenePass::ScenePass(gpu::ShaderLibrary& shaders, MeshCache& meshes) : shaders_(shaders), meshes_(meshes) {}

void ScenePass::invalidate() {
    textures_.clear();
    previousMvp_.clear();
}

const gpu::Texture2D* ScenePass::sceneTexture(int index) {
    if (index < 0 || static_cast<size_t>(index) >= scene_->textures.size()) return nullptr;
    auto it = textures_.find(index);
    if (it != textures_.end()) return &it->second;
    const Texture& t = scene_->textures[static_cast<size_t>(index)];
    if (t.width <= 0 || t.height <= 0 ||
        t.pixels.size() < static_cast<size_t>(t.width * t.height * std::max(t.channels, 1)))
        return nullptr;
    std::vector<unsigned char> rgba(static_cast<size_t>(t.width) * static_cast<size_t>(t.height) * 4, 255);
    for (size_t i = 0, n = static_cast<size_t>(t.width) * static_cast<size_t>(t.height); i < n; ++i)
        for (size_t c = 0; c < 4; ++c) {
            auto ch = static_cast<size_t>(t.channels);
            if (c < ch)
                rgba[i * 4 + c] = t.pixels[i * ch + c];
            else if (c < 3 && ch < 3)
                rgba[i * 4 + c] = t.pixels[i * ch]; // grey
        }
    int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(t.width, t.height))));
    gpu::Texture2D tex(t.width, t.height, gpu::Format::RGBA8, true, levels);
    tex.setWrap(GL_REPEAT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    tex.upload(rgba.data(), GL_RGBA, GL_UNSIGNED_BYTE);
    glGenerateTextureMipmap(tex.id());
    return &textures_.emplace(index, std::move(tex)).first->second;
}

void ScenePass::execute(const Scene& scene, const ViewCamera& camera, Extent extent) {
    scene_ = &scene;
    const float zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < 8; ++i) glClearBufferfv(GL_COLOR, i, zero);
    const float one = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &one);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);

    const gpu::Program* prog = shaders_.program("framework/scene.vert", "framework/scene.frag");
    if (!prog) return;
    prog->use();
    const glm::mat4 viewProj = camera.projection * camera.view;
    prog->set("u_viewProj", viewProj);
    prog->set("u_cameraPosition", camera.position());
    prog->set("u_viewport", glm::vec2(extent.width, extent.height));

    // Lights: the scene's, or a default key light from the upper left of the view.
    const auto world = scene.worldMatrices();
    int count = 0;
    for (size_t n = 0; n < scene.nodes.size() && count < 4; ++n) {
        int li = scene.nodes[n].light;
        if (li < 0 || static_cast<size_t>(li) >= scene.lights.size()) continue;
        const Light& l = scene.lights[static_cast<size_t>(li)];
        glm::vec4 pos =
            l.type == LightType::Directional
                ? glm::vec4(glm::normalize(glm::vec3(world[n] * glm::vec4(0, 0, 1, 0)) + 1e-30f), 0.0f)
                : glm::vec4(glm::vec3(world[n][3]), 1.0f);
        std::string i = "[" + std::to_string(count) + "]";
        prog->set("u_lightPosition" + i, pos);
        float intensity =
            l.type == LightType::Directional ? l.intensity : std::min(l.intensity / 100.0f, 10.0f);
        prog->set("u_lightColor" + i, l.color * std::min(intensity, 10.0f));
        ++count;
    }
    if (count == 0) {
        glm::mat4 invView = glm::inverse(camera.view);
        glm::vec3 dir = glm::normalize(glm::vec3(invView * glm::vec4(-0.5f, 0.7f, 0.6f, 0.0f)));
        prog->set("u_lightPosition[0]", glm::vec4(dir, 0.0f));
        prog->set("u_lightColor[0]", glm::vec3(0.9f));
        count = 1;
    }
    prog->set("u_lightCount", count);
    prog->set("u_ambient", glm::vec3(0.15f));
    for (GLuint loc = 4; loc < 8; ++loc) glVertexAttrib3f(loc, 0.0f, 0.0f, 0.0f); // unpainted maps read 0

    std::map<size_t, glm::mat4> currentMvp;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (!node.visible || node.mesh < 0 || static_cast<size_t>(node.mesh) >= scene.meshes.size()) continue;
        const glm::mat4& model = world[n];
        glm::mat4 mvp = viewProj * model;
        auto prev = previousMvp_.find(n);
        currentMvp[n] = mvp;
        prog->set("u_model", model);
        prog->set("u_normalMatrix", glm::mat3(glm::inverseTranspose(model)));
        prog->set("u_prevModelViewProj", prev == previousMvp_.end() ? mvp : prev->second);
        for (const Primitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
            const Material* mat = p.material >= 0 && static_cast<size_t>(p.material) < scene.materials.size()
                                      ? &scene.materials[static_cast<size_t>(p.material)]
                                      : nullptr;
            if (mat && mat->kind == MaterialKind::Proxy) continue; // proxies draw in their own pass
            glm::vec4 base = mat ? mat->baseColorFactor : glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
            prog->set("u_baseColor", base);
            const gpu::Texture2D* albedo =
                mat && p.hasTexcoords ? sceneTexture(mat->baseColorTexture.texture) : nullptr;
            prog->set("u_hasAlbedo", albedo ? 1 : 0);
            if (albedo) {
                albedo->bind(0);
                prog->set("u_albedo", 0);
            }
            glm::mat3 uvT(1.0f);
            if (mat && mat->baseColorTexture.hasTransform) {
                const TextureRef& r = mat->baseColorTexture;
                float c = std::cos(r.rotation), s = std::sin(r.rotation);
                glm::mat3 t(1, 0, 0, 0, 1, 0, r.offset.x, r.offset.y, 1);
                glm::mat3 rot(c, -s, 0, s, c, 0, 0, 0, 1);
                glm::mat3 sc(r.scale.x, 0, 0, 0, r.scale.y, 0, 0, 0, 1);
                uvT = t * rot * sc;
            }
            prog->set("u_uvTransform", uvT);
            prog->set("u_hasVertexColor", p.hasColors ? 1 : 0);
            prog->set("u_alphaCutoff", mat && mat->alphaMode == AlphaMode::Mask ? mat->alphaCutoff : -1.0f);
            if (mat && !mat->doubleSided) {
                glEnable(GL_CULL_FACE);
                glCullFace(GL_BACK);
            } else {
                glDisable(GL_CULL_FACE);
            }
            GpuPrimitive& g = meshes_.get(p);
            if (g.indexCount == 0) continue;
            g.vao.bind();
            glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
        }
    }
    previousMvp_ = std::move(currentMvp);
    scene_ = nullptr;
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(0);
}

} // namespace easel::render
