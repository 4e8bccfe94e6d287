#include "render/scene_pass.h"

#include "style/material_decl.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace easel::render {

namespace {

constexpr int kAlbedoUnit = 0, kNormalUnit = 1, kSpecularUnit = 2, kCookieUnit = 3, kShadowUnit = 4;
constexpr int kEmissiveUnit = kCookieUnit; // cookies are proxies', emission painterly materials'
constexpr int kControlAttachments = 4;     // attachments 3..6
constexpr int kMaxShadowMaps = 8;

bool has(const std::vector<std::string>& defines, const char* name) {
    return std::find(defines.begin(), defines.end(), name) != defines.end();
}

float finiteOr(double v, double fallback) {
    return static_cast<float>(std::isfinite(v) ? v : fallback);
}

// A declared number, clamped to its hard range (values set directly in Material::painterly bypass
// validation; the shader must never see NaN, Inf or out-of-range values).
float number(const ParamSet& set, const ParamValues& values, const char* name) {
    const ParamDecl* d = set.find(name);
    double def = std::get<double>(d->defaultValue);
    double v = paramNumber(values, *d);
    if (!std::isfinite(v)) v = def;
    return static_cast<float>(std::clamp(v, d->hardMin, d->hardMax));
}

glm::vec3 colour(const ParamSet& set, const ParamValues& values, const char* name) {
    const ParamDecl* d = set.find(name);
    glm::vec3 def = std::get<glm::vec3>(d->defaultValue);
    glm::vec3 v = paramColor(values, *d);
    for (int i = 0; i < 3; ++i)
        v[i] = std::clamp(finiteOr(v[i], def[i]), static_cast<float>(d->hardMin),
                          static_cast<float>(d->hardMax));
    return v;
}

bool flag(const ParamSet& set, const ParamValues& values, const char* name) {
    return paramBool(values, *set.find(name));
}

glm::mat3 uvTransform(const TextureRef& r) {
    if (!r.hasTransform) return glm::mat3(1.0f);
    float c = std::cos(r.rotation), s = std::sin(r.rotation);
    glm::mat3 t(1, 0, 0, 0, 1, 0, r.offset.x, r.offset.y, 1);
    glm::mat3 rot(c, -s, 0, s, c, 0, 0, 0, 1);
    glm::mat3 sc(r.scale.x, 0, 0, 0, r.scale.y, 0, 0, 0, 1);
    return t * rot * sc;
}

const Material& defaultMaterial() {
    static const Material m = [] {
        Material d;
        d.name = "default";
        d.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
        return d;
    }();
    return m;
}

void setDepthCompare(const gpu::Texture2D& t) {
    glTextureParameteri(t.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(t.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
}

glm::vec3 anyPerpendicularUp(glm::vec3 dir) {
    return std::abs(dir.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

} // namespace

ScenePass::ScenePass(gpu::ShaderLibrary& shaders, MeshCache& meshes) : shaders_(shaders), meshes_(meshes) {}

void ScenePass::invalidate() {
    textures_.clear();
    previousMvp_.clear();
}

void ScenePass::setMaxLights(int count) {
    maxLights_ = std::clamp(count, 1, 16);
}

void ScenePass::setShadowMapSize(int size) {
    shadowMapSize_ = std::clamp(size, 16, 8192);
    shadowMaps_.clear();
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
    // One- and two-channel images: the last channel is alpha for cookies (grey + alpha) and masks.
    if (t.channels == 2)
        for (size_t i = 0, n = static_cast<size_t>(t.width) * static_cast<size_t>(t.height); i < n; ++i)
            rgba[i * 4 + 3] = t.pixels[i * 2 + 1];
    int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(t.width, t.height))));
    gpu::Texture2D tex(t.width, t.height, gpu::Format::RGBA8, true, levels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    tex.upload(rgba.data(), GL_RGBA, GL_UNSIGNED_BYTE);
    glGenerateTextureMipmap(tex.id());
    // The glTF sampler state (unset: repeat, trilinear).
    auto wrap = [](int mode) {
        return mode == GL_CLAMP_TO_EDGE || mode == GL_MIRRORED_REPEAT ? static_cast<GLint>(mode)
                                                                      : static_cast<GLint>(GL_REPEAT);
    };
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, wrap(t.wrapS));
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, wrap(t.wrapT));
    if (t.magFilter == GL_NEAREST) glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    if (t.minFilter == GL_NEAREST || t.minFilter == GL_NEAREST_MIPMAP_NEAREST ||
        t.minFilter == GL_LINEAR_MIPMAP_NEAREST || t.minFilter == GL_NEAREST_MIPMAP_LINEAR ||
        t.minFilter == GL_LINEAR)
        glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, t.minFilter);
    return &textures_.emplace(index, std::move(tex)).first->second;
}

const gpu::Texture2D& ScenePass::fallbackTexture(int which) {
    gpu::Texture2D& t = fallback_[which];
    if (!t) {
        t = gpu::Texture2D(1, 1, gpu::Format::RGBA8, false);
        const unsigned char white[4] = {255, 255, 255, 255}, flat[4] = {128, 128, 255, 255};
        t.upload(which == 0 ? white : flat, GL_RGBA, GL_UNSIGNED_BYTE);
    }
    return t;
}

std::vector<ScenePass::LightData> ScenePass::collectLights(const Scene& scene, const ViewCamera& camera,
                                                           const std::vector<glm::mat4>& world) const {
    std::vector<LightData> out;
    for (size_t n = 0; n < scene.nodes.size() && static_cast<int>(out.size()) < maxLights_; ++n) {
        int li = scene.nodes[n].light;
        if (li < 0 || static_cast<size_t>(li) >= scene.lights.size()) continue;
        const Light& l = scene.lights[static_cast<size_t>(li)];
        LightData d;
        d.type = l.type;
        glm::vec3 towards = glm::vec3(world[n] * glm::vec4(0, 0, 1, 0));
        float len = glm::length(towards);
        towards = len > 1e-20f && std::isfinite(len) ? towards / len : glm::vec3(0, 1, 0);
        d.position = l.type == LightType::Directional ? glm::vec4(towards, 0.0f)
                                                      : glm::vec4(glm::vec3(world[n][3]), 1.0f);
        float intensity = l.type == LightType::Directional ? l.intensity : l.intensity / 100.0f;
        intensity = std::clamp(finiteOr(intensity, 1.0), 0.0f, 10.0f);
        glm::vec3 c = glm::clamp(l.color, glm::vec3(0.0f), glm::vec3(1000.0f));
        d.color = c * intensity;
        float outer = std::clamp(finiteOr(l.outerConeAngle, 0.785), 1e-3f, 1.5707f);
        float inner = std::clamp(finiteOr(l.innerConeAngle, 0.0), 0.0f, outer);
        d.spot = glm::vec4(-towards, l.type == LightType::Spot ? std::cos(outer) : -1.0f);
        d.params = glm::vec4(std::max(finiteOr(l.range, 0.0), 0.0f), std::cos(inner),
                             l.type == LightType::Spot ? 1.0f : 0.0f, -1.0f);
        d.castShadows = l.castShadows && l.type != LightType::Point;
        out.push_back(d);
    }
    if (out.empty()) {
        // A default key light from the upper left of the view.
        LightData d;
        glm::mat4 invView = glm::inverse(camera.view);
        glm::vec3 dir = glm::normalize(glm::vec3(invView * glm::vec4(-0.5f, 0.7f, 0.6f, 0.0f)));
        d.position = glm::vec4(dir, 0.0f);
        d.color = glm::vec3(0.9f);
        out.push_back(d);
    }
    return out;
}

void ScenePass::renderShadowMaps(const Scene& scene, const std::vector<glm::mat4>& world,
                                 std::vector<LightData>& lights, const std::vector<DrawItem>& items) {
    auto bounds = scene.bounds();
    if (!bounds) return;
    glm::vec3 centre = (bounds->min + bounds->max) * 0.5f;
    float radius = std::max(glm::length(bounds->max - bounds->min) * 0.5f, 1e-3f);
    if (!std::isfinite(radius) || !std::isfinite(centre.x + centre.y + centre.z)) return;
    const gpu::Program* prog = shaders_.program("materials/material.vert", "materials/shadow.frag");
    if (!prog) return;

    GLint previousFbo = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFbo);
    glGetIntegerv(GL_VIEWPORT, viewport);
    if (!shadowFbo_) shadowFbo_ = gpu::Framebuffer::create();
    glNamedFramebufferDrawBuffer(shadowFbo_.id(), GL_NONE);
    glNamedFramebufferReadBuffer(shadowFbo_.id(), GL_NONE);
    prog->use();
    glViewport(0, 0, shadowMapSize_, shadowMapSize_);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    for (LightData& l : lights) {
        if (!l.castShadows || shadowMapsRendered_ >= kMaxShadowMaps) continue;
        glm::mat4 view, proj;
        if (l.type == LightType::Directional) {
            glm::vec3 dir(l.position);
            view = glm::lookAt(centre + dir * radius * 2.0f, centre, anyPerpendicularUp(dir));
            proj = glm::ortho(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
            l.shadowBias = 0.002f;
        } else {
            glm::vec3 p(l.position), axis(l.spot);
            float farPlane = glm::length(p - centre) + radius * 2.0f;
            float nearPlane = std::max(farPlane * 1e-3f, 1e-3f);
            float fov = std::clamp(2.0f * std::acos(std::clamp(l.spot.w, -1.0f, 1.0f)), 0.02f, 3.0f);
            view = glm::lookAt(p, p + axis, anyPerpendicularUp(axis));
            proj = glm::perspective(fov, 1.0f, nearPlane, farPlane);
            l.shadowBias = 0.0005f;
        }
        auto index = static_cast<size_t>(shadowMapsRendered_);
        if (shadowMaps_.size() <= index) {
            shadowMaps_.emplace_back(shadowMapSize_, shadowMapSize_, gpu::Format::Depth32F, true);
            setDepthCompare(shadowMaps_.back());
        }
        shadowFbo_.attachDepth(shadowMaps_[index]);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, shadowFbo_.id());
        const float one = 1.0f;
        glClearBufferfv(GL_DEPTH, 0, &one);
        l.shadowMatrix = proj * view;
        prog->set("u_viewProj", l.shadowMatrix);
        prog->set("u_uvTransform", glm::mat3(1.0f));
        for (const DrawItem& it : items) {
            if (it.material->kind == MaterialKind::Proxy) continue; // proxies never cast shadows
            if (!flag(painterlyParams(), it.material->painterly, painterly::kCastShadows)) continue;
            GpuPrimitive& g = meshes_.get(*it.primitive);
            if (g.indexCount == 0) continue;
            prog->set("u_model", world[it.node]);
            prog->set("u_normalMatrix", glm::mat3(1.0f));
            prog->set("u_prevModelViewProj", glm::mat4(1.0f));
            g.vao.bind();
            glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
        }
        l.params.w = static_cast<float>(shadowMapsRendered_);
        ++shadowMapsRendered_;
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousFbo));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

void ScenePass::setSceneControls(const gpu::Program& prog) const {
    const Stylization::Controls& ctl = scene_->stylization.controls;
    const ParamSet& ns = noiseParams();
    auto clampTo = [&](float x, const char* name, float def) {
        const ParamDecl* d = ns.find(name);
        return std::clamp(finiteOr(x, def), static_cast<float>(d->hardMin), static_cast<float>(d->hardMax));
    };
    prog.set("u_sceneNoiseScale", sceneNoiseScale_);
    for (size_t i = 0; i < ctl.offset.size(); ++i) {
        const std::string k = "[" + std::to_string(i) + "]";
        prog.set("u_sceneOffset" + k, std::clamp(finiteOr(ctl.offset[i], 0.0), -10.0f, 10.0f));
        const NoiseFx& n = ctl.noise[i];
        float space = n.enabled ? 1.0f + static_cast<float>(static_cast<int>(n.space)) : 0.0f;
        prog.set("u_sceneNoise" + k,
                 glm::vec4(clampTo(n.scale, "scale", 1.0f), clampTo(n.intensity, "intensity", 1.0f),
                           clampTo(n.shift, "shift", 0.0f), space));
    }
}

const gpu::Program* ScenePass::setupProgram(const DrawItem& item, const ViewCamera& camera, Extent extent,
                                            const std::vector<LightData>& lights) {
    const bool proxy = item.material->kind == MaterialKind::Proxy;
    const gpu::Program* prog = shaders_.program(
        "materials/material.vert", proxy ? "materials/proxy.frag" : "materials/painterly.frag", item.defines);
    if (!prog) return nullptr;
    prog->use();
    if (configured_.insert(prog).second) {
        prog->set("u_viewProj", camera.projection * camera.view);
        prog->set("u_cameraPosition", camera.position());
        prog->set("u_cameraForward", camera.forward());
        prog->set("u_orthographic", camera.orthographic ? 1 : 0);
        prog->set("u_viewport", glm::vec2(extent.width, extent.height));
        if (!proxy) {
            setSceneControls(*prog);
            prog->set("u_lightCount", static_cast<int>(lights.size()));
            for (size_t i = 0; i < lights.size(); ++i) {
                std::string k = "[" + std::to_string(i) + "]";
                prog->set("u_lightPosition" + k, lights[i].position);
                prog->set("u_lightColor" + k, lights[i].color);
                prog->set("u_lightSpot" + k, lights[i].spot);
                prog->set("u_lightParams" + k, lights[i].params);
                prog->set("u_shadowMatrix" + k, lights[i].shadowMatrix);
                prog->set("u_shadowBias" + k, lights[i].shadowBias);
            }
            if (has(item.defines, "USE_SHADOWS")) {
                if (!dummyShadow_) {
                    dummyShadow_ = gpu::Texture2D(1, 1, gpu::Format::Depth32F, false);
                    const float one = 1.0f;
                    dummyShadow_.upload(&one, GL_DEPTH_COMPONENT, GL_FLOAT);
                    setDepthCompare(dummyShadow_);
                }
                for (int i = 0; i < maxLights_; ++i)
                    prog->set("u_shadowMap[" + std::to_string(i) + "]", kShadowUnit + i);
            }
        }
    }
    return prog;
}

void ScenePass::setMaterialUniforms(const gpu::Program& prog, const Material& mat, const Primitive& p,
                                    const std::vector<std::string>& defines) {
    const ParamValues& v = mat.painterly;
    // A texture slot: the scene texture (or the fallback: 0 white, 1 flat normal) on `unit`, the sampler
    // uniform pointing at it and, when named, the slot's KHR_texture_transform.
    auto bindMap = [&](const TextureRef& ref, int fallback, int unit, const char* sampler,
                       const char* transform) {
        const gpu::Texture2D* t = p.hasTexcoords ? sceneTexture(ref.texture) : nullptr;
        (t ? *t : fallbackTexture(fallback)).bind(unit);
        prog.set(sampler, unit);
        if (transform) prog.set(transform, uvTransform(ref));
    };
    // NoiseFX (both kinds).
    if (has(defines, "USE_NOISE"))
        for (size_t i = 0; i < mat.noise.size(); ++i) {
            const NoiseFx& n = mat.noise[i];
            const ParamSet& ns = noiseParams();
            auto clampTo = [&](float x, const char* name, float def) {
                const ParamDecl* d = ns.find(name);
                return std::clamp(finiteOr(x, def), static_cast<float>(d->hardMin),
                                  static_cast<float>(d->hardMax));
            };
            prog.set("u_noise[" + std::to_string(i) + "]",
                     glm::vec3(clampTo(n.scale, "scale", 1.0f), clampTo(n.intensity, "intensity", 1.0f),
                               clampTo(n.shift, "shift", 0.0f)));
        }
    if (mat.kind == MaterialKind::Proxy) {
        const ParamSet& s = proxyParams();
        prog.set("u_feathering", number(s, v, proxy::kFeathering));
        prog.set("u_controlScale", number(s, v, "controlScale"));
        prog.set("u_cookieInvert", flag(s, v, proxy::kCookieInvert) ? 1 : 0);
        if (has(defines, "USE_COOKIE"))
            bindMap(mat.cookieTexture, 0, kCookieUnit, "u_cookieMap", "u_cookieUvTransform");
        return;
    }
    const ParamSet& s = painterlyParams();
    glm::vec4 base = mat.baseColorFactor;
    for (int i = 0; i < 4; ++i) base[i] = std::clamp(finiteOr(base[i], 1.0), 0.0f, 1.0f);
    prog.set("u_baseColor", base);
    prog.set("u_hasVertexColor", p.hasColors ? 1 : 0);
    prog.set("u_uvTransform", uvTransform(mat.baseColorTexture));
    prog.set("u_colorTint", colour(s, v, "colorTint"));
    prog.set("u_diffuseFactor", number(s, v, "diffuseFactor"));
    prog.set("u_shadeColor", colour(s, v, "shadeColor"));
    prog.set("u_shadeOverride", flag(s, v, "shadeOverride") ? 1 : 0);
    prog.set("u_shadeWrap", number(s, v, "shadeWrap"));
    prog.set("u_cangiante", number(s, v, "cangiante"));
    prog.set("u_cangianteArea", number(s, v, "cangianteArea"));
    prog.set("u_diluteColor", colour(s, v, "diluteColor"));
    prog.set("u_dilutePaint", number(s, v, "dilutePaint"));
    prog.set("u_diluteArea", number(s, v, "diluteArea"));
    prog.set("u_highlightRollOff", number(s, v, "highlightRollOff"));
    prog.set("u_highlightTransparency", number(s, v, "highlightTransparency"));
    prog.set("u_specularColor", colour(s, v, "specularColor"));
    prog.set("u_specularRollOff", number(s, v, "specularRollOff"));
    prog.set("u_specularRollOffUV",
             glm::vec2(number(s, v, "specularRollOffU"), number(s, v, "specularRollOffV")));
    prog.set("u_specularDiffusion", number(s, v, "specularDiffusion"));
    prog.set("u_specularTransparency", number(s, v, "specularTransparency"));
    prog.set("u_transparency", number(s, v, "transparency"));
    prog.set("u_bumpDepth",
             number(s, v, "bumpDepth") * std::clamp(finiteOr(mat.normalTexture.strength, 1.0), -5.0f, 5.0f));
    prog.set("u_invertUV",
             glm::vec2(flag(s, v, "invertU") ? -1.0f : 1.0f, flag(s, v, "invertV") ? -1.0f : 1.0f));
    prog.set("u_alphaCutoff", number(s, v, painterly::kAlphaMaskCutoff));
    glm::vec3 emissive = mat.emissiveFactor * finiteOr(mat.emissiveStrength, 1.0);
    for (int i = 0; i < 3; ++i) emissive[i] = std::clamp(finiteOr(emissive[i], 0.0), 0.0f, 1000.0f);
    prog.set("u_emissive", emissive);
    if (has(defines, "USE_EMISSIVE_TEXTURE"))
        bindMap(mat.emissiveTexture, 0, kEmissiveUnit, "u_emissiveMap", "u_emissiveUvTransform");
    if (has(defines, "USE_ALBEDO_TEXTURE"))
        bindMap(mat.baseColorTexture, 0, kAlbedoUnit, "u_albedoMap", nullptr);
    if (has(defines, "USE_NORMAL_MAP"))
        bindMap(mat.normalTexture, 1, kNormalUnit, "u_normalMap", "u_normalUvTransform");
    if (has(defines, "USE_SPECULAR_MAP"))
        bindMap(mat.specularTexture, 0, kSpecularUnit, "u_specularMap", "u_specularUvTransform");
    if (has(defines, "USE_SHADOWS"))
        for (int i = 0; i < maxLights_; ++i)
            (static_cast<size_t>(i) < shadowMaps_.size() && i < shadowMapsRendered_
                 ? shadowMaps_[static_cast<size_t>(i)]
                 : dummyShadow_)
                .bind(kShadowUnit + i);
}

void ScenePass::drawItem(const DrawItem& item, const gpu::Program& prog, const std::vector<glm::mat4>& world,
                         const glm::mat4& viewProj, std::map<size_t, glm::mat4>& currentMvp) {
    const glm::mat4& model = world[item.node];
    glm::mat4 mvp = viewProj * model;
    auto prev = previousMvp_.find(item.node);
    currentMvp[item.node] = mvp;
    prog.set("u_model", model);
    prog.set("u_normalMatrix", glm::mat3(glm::inverseTranspose(model)));
    prog.set("u_prevModelViewProj", prev == previousMvp_.end() ? mvp : prev->second);
    setMaterialUniforms(prog, *item.material, *item.primitive, item.defines);
    if (item.material->doubleSided || has(item.defines, "FLIP_BACK_FACES")) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    }
    GpuPrimitive& g = meshes_.get(*item.primitive);
    if (g.indexCount == 0) return;
    g.vao.bind();
    glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
}

void ScenePass::execute(const Scene& scene, const ViewCamera& camera, Extent extent) {
    scene_ = &scene;
    configured_.clear();
    // Scene-wide NoiseFX is scaled to the scene: its 3D positions are multiplied by 3 / (bounding radius),
    // so a preset's noise has the same size on a demo in metres and an engine in millimetres.
    if (auto b = scene.bounds()) {
        float radius = 0.5f * glm::length(b->max - b->min);
        sceneNoiseScale_ = std::isfinite(radius) && radius > 1e-20f ? 3.0f / radius : 1.0f;
    } else {
        sceneNoiseScale_ = 1.0f;
    }
    shadowMapsRendered_ = 0;
    const auto world = scene.worldMatrices();
    const glm::mat4 viewProj = camera.projection * camera.view;
    const std::string lightDefine = "MAX_LIGHTS=" + std::to_string(maxLights_);

    // What to draw, with each primitive's variant (only the variants used here get compiled).
    std::vector<DrawItem> opaque, transparent, proxies;
    bool shadows = false;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (!node.visible || node.mesh < 0 || static_cast<size_t>(node.mesh) >= scene.meshes.size()) continue;
        glm::vec4 view = camera.view * world[n][3];
        for (const Primitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
            const Material* mat = p.material >= 0 && static_cast<size_t>(p.material) < scene.materials.size()
                                      ? &scene.materials[static_cast<size_t>(p.material)]
                                      : &defaultMaterial();
            DrawItem item{n, &p, mat, materialDefines(*mat, scene), -view.z};
            if (mat->kind != MaterialKind::Proxy) item.defines.push_back(lightDefine);
            std::sort(item.defines.begin(), item.defines.end());
            if (mat->kind == MaterialKind::Proxy)
                proxies.push_back(std::move(item));
            else {
                shadows = shadows || has(item.defines, "USE_SHADOWS");
                (has(item.defines, "USE_TRANSPARENCY") ? transparent : opaque).push_back(std::move(item));
            }
        }
    }
    std::vector<LightData> lights = collectLights(scene, camera, world);
    if (shadows) {
        std::vector<DrawItem> casters = opaque;
        casters.insert(casters.end(), transparent.begin(), transparent.end());
        renderShadowMaps(scene, world, lights, casters);
    }

    const float zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < 8; ++i) glClearBufferfv(GL_COLOR, i, zero);
    const float one = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &one);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    for (GLuint loc = 4; loc < 8; ++loc) glVertexAttrib3f(loc, 0.0f, 0.0f, 0.0f); // unpainted maps read 0
    glVertexAttrib4f(8, 0.0f, 0.0f, 0.0f, 0.0f);                                  // no tangents

    std::map<size_t, glm::mat4> currentMvp;
    for (const DrawItem& item : opaque)
        if (const gpu::Program* prog = setupProgram(item, camera, extent, lights))
            drawItem(item, *prog, world, viewProj, currentMvp);

    // Transparent painterly materials: back to front, blended over colour, diffuse and specular; the
    // background is weighted by transparentTint x (1 - opacity).
    std::stable_sort(transparent.begin(), transparent.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.viewDepth > b.viewDepth; });
    if (!transparent.empty()) {
        glDepthMask(GL_FALSE);
        for (GLuint i = 0; i < 3; ++i) glEnablei(GL_BLEND, i);
        glBlendFuncSeparatei(1, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glBlendFuncSeparatei(2, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glBlendFuncSeparatei(0, GL_SRC_ALPHA, GL_CONSTANT_COLOR, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        for (const DrawItem& item : transparent) {
            const gpu::Program* prog = setupProgram(item, camera, extent, lights);
            if (!prog) continue;
            const ParamSet& s = painterlyParams();
            float opacity = std::clamp(finiteOr(item.material->baseColorFactor.a, 1.0), 0.0f, 1.0f) *
                            (1.0f - number(s, item.material->painterly, "transparency"));
            glm::vec3 tint = colour(s, item.material->painterly, "transparentTint") * (1.0f - opacity);
            glBlendColor(tint.r, tint.g, tint.b, 1.0f - opacity);
            drawItem(item, *prog, world, viewProj, currentMvp);
        }
        for (GLuint i = 0; i < 3; ++i) glDisablei(GL_BLEND, i);
        glDepthMask(GL_TRUE);
    }

    // Proxies: only the control maps, additive, depth-tested against the scene, no depth writes.
    if (!proxies.empty()) {
        glDepthMask(GL_FALSE);
        for (GLuint i : {0u, 1u, 2u, 7u}) glColorMaski(i, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        for (int i = 0; i < kControlAttachments; ++i) {
            auto b = static_cast<GLuint>(3 + i);
            glEnablei(GL_BLEND, b);
            glBlendEquationi(b, GL_FUNC_ADD);
            glBlendFunci(b, GL_ONE, GL_ONE);
        }
        std::map<size_t, glm::mat4> ignored; // proxies leave velocity untouched
        for (const DrawItem& item : proxies)
            if (const gpu::Program* prog = setupProgram(item, camera, extent, lights))
                drawItem(item, *prog, world, viewProj, ignored);
        for (int i = 0; i < kControlAttachments; ++i) glDisablei(GL_BLEND, static_cast<GLuint>(3 + i));
        for (GLuint i : {0u, 1u, 2u, 7u}) glColorMaski(i, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
    }

    previousMvp_ = std::move(currentMvp);
    scene_ = nullptr;
    glBlendColor(0, 0, 0, 0);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(0);
}

} // namespace easel::render
