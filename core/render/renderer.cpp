#include "render/renderer.h"

#include "style/substrate.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace easel::render {
namespace {

constexpr const char* kFullscreenVs = "common/fullscreen.vert";

std::vector<TargetDecl> allTargets(const StyleDecl& style, TargetPrecision precision) {
    std::vector<TargetDecl> t = frameworkDecl().targets;
    t.insert(t.end(), style.targets.begin(), style.targets.end());
    for (auto& d : t) d.format = targetFormatFor(d, precision);
    return t;
}

float paramOr(const ParamValues& values, const ParamDecl* decl, float fallback) {
    return decl ? static_cast<float>(paramNumber(values, *decl)) : fallback;
}

} // namespace

Renderer::Renderer(gpu::ShaderLibrary& shaders) : shaders_(shaders), scenePass_(shaders, meshes_) {
    emptyVao_ = gpu::VertexArray::create();
    presentFbo_ = gpu::Framebuffer::create();
    graph_.setKept({"output"});
    graph_.setCopyFunction([this](const gpu::Texture2D& from, Extent to) {
        const gpu::Program* prog = shaders_.program(kFullscreenVs, "common/copy.frag");
        if (!prog) return;
        prog->use();
        prog->set("u_targetSize", glm::vec2(to.width, to.height));
        from.bind(0);
        prog->set("u_source", 0);
        glBindVertexArray(emptyVao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
    });
}

void Renderer::keepTargets(const std::set<std::string>& names) {
    std::set<std::string> kept = names;
    kept.erase("");
    kept.insert("output");
    graph_.setKept(std::move(kept));
}

void Renderer::setQuality(const RenderQuality& q) {
    quality_ = q;
    quality_.shadowMapSize = std::clamp(q.shadowMapSize, 16, 8192);
    quality_.maxLights = std::clamp(q.maxLights, 1, 16);
    if (scenePass_.shadowMapSize() != quality_.shadowMapSize)
        scenePass_.setShadowMapSize(quality_.shadowMapSize);
    if (scenePass_.maxLights() != quality_.maxLights) scenePass_.setMaxLights(quality_.maxLights);
}

void Renderer::invalidateScene() {
    meshes_.clear();
    scenePass_.invalidate();
}

RenderCounts Renderer::counts() const {
    RenderCounts c;
    c.framesRendered = frames_;
    c.graphBuilds = graphBuilds_;
    c.targetsAllocated = graph_.targets().size();
    c.targetBytes = graph_.targetBytes();
    c.shaderVariants = shaders_.variantCount();
    c.shaderCompiles = shaders_.compileCount();
    c.uploads = meshes_.stats();
    c.frameBytesUploaded = frameBytesUploaded_;
    for (const GraphPass& p : graph_.passes()) c.passesSkipped += p.skipped ? 1 : 0;
    c.parametersBaked = parametersBaked_;
    c.parametersHeldBack = parametersHeldBack_;
    return c;
}

glm::vec2 Renderer::depthRange(const Scene& scene, const ViewCamera& camera, float margin) {
    auto b = scene.bounds();
    if (!b) return {camera.znear, std::max(camera.zfar, camera.znear + 1.0f)};
    float lo = std::numeric_limits<float>::max(), hi = -std::numeric_limits<float>::max();
    for (int i = 0; i < 8; ++i) {
        glm::vec3 c((i & 1) ? b->max.x : b->min.x, (i & 2) ? b->max.y : b->min.y,
                    (i & 4) ? b->max.z : b->min.z);
        float z = -(camera.view * glm::vec4(c, 1.0f)).z;
        lo = std::min(lo, z);
        hi = std::max(hi, z);
    }
    lo = std::max(lo, camera.orthographic ? lo : camera.znear);
    if (!(hi > lo)) hi = lo + 1e-6f * std::max(1.0f, std::abs(lo));
    float span = hi - lo;
    return {lo - span * margin, hi + span * margin};
}

void Renderer::ensureGraph(const StyleDecl& style, Extent scaled, Extent output) {
    if (graph_.built() && styleName_ == style.name && builtPrecision_ == quality_.precision) {
        graph_.resize(scaled, output);
        return;
    }
    std::vector<GraphPass> passes;
    auto add = [&](const PassDecl& d) {
        GraphPass p;
        p.decl = d;
        if (d.kind == PassKind::Scene)
            p.execute = [this](PassContext& ctx) { scenePass_.execute(*scene_, camera_, ctx.extent); };
        else
            p.execute = [this, d](PassContext& ctx) { runFullscreen(d, ctx); };
        passes.push_back(std::move(p));
    };
    for (const auto& d : framePasses(style)) add(d);
    graph_.build(std::move(passes), allTargets(style, quality_.precision), scaled, output);
    styleName_ = style.name;
    builtPrecision_ = quality_.precision;
    ++graphBuilds_;
}

void Renderer::render(const Scene& scene, const ViewCamera& camera, Extent viewport, float renderScale) {
    const std::string& styleName = styleOverride_.empty() ? scene.stylization.style : styleOverride_;
    const StyleDecl* style = findStyle(styleName);
    if (!style) throw std::runtime_error("unknown style '" + styleName + "'");
    if (scene.serial.value() != sceneSerial_) { // another scene (maybe at a freed scene's address)
        invalidateScene();
        sceneSerial_ = scene.serial.value();
    }
    const ParamValues& params = scene.stylization.params;
    const ParamSet& fw = frameworkDecl().params;
    float scale = renderScale > 0.0f ? renderScale : paramOr(params, fw.find("renderScale"), 1.0f);
    scale = std::clamp(std::isfinite(scale) ? scale : 1.0f, 0.25f, 2.0f);
    viewport.width = std::clamp(viewport.width, 1, 16384);
    viewport.height = std::clamp(viewport.height, 1, 16384);
    // The internal targets must fit the driver's texture limit: a render scale above 1 on a large
    // viewport (8K at 2x) is lowered to the largest that fits, and the parameters scale with it.
    const float largest = static_cast<float>(gpu::maxTextureSize());
    scale = std::min(
        {scale, largest / static_cast<float>(viewport.width), largest / static_cast<float>(viewport.height)});
    const auto fit = [&](int size) {
        return std::clamp(static_cast<int>(std::lround(static_cast<float>(size) * scale)), 1,
                          static_cast<int>(largest));
    };
    Extent scaled{fit(viewport.width), fit(viewport.height)};
    scene_ = &scene;
    style_ = style;
    camera_ = camera;
    viewport_ = viewport;
    renderScale_ = scale;
    depthRange_ = depthRange(scene, camera, paramOr(params, fw.find("depthRangeMargin"), 0.05f));
    ensureGraph(*style, scaled, viewport);
    if (const ParamDecl* aa = fw.find("antiAliasing"))
        graph_.setEnabled("antiAliasing",
                          paramBool(params, *aa) && quality_.antiAliasing != AntiAliasingMode::Off);
    updatePaper();
    live_ = allControlsLive_ ? ControlSet().set() : easel::liveControls(scene);
    for (const GraphPass& p : graph_.passes())
        if (!p.decl.skipUnless.empty()) {
            bool any = false;
            for (ControlChannel c : p.decl.skipUnless)
                any = any || live_.test(static_cast<size_t>(c.index()));
            graph_.setSkipped(p.decl.name, !any);
        }

    GLint unpack = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    parametersBaked_ = parametersHeldBack_ = 0;
    graph_.execute();
    previousViewProj_ = camera.projection * camera.view;
    ++frames_;
    const size_t uploaded = meshes_.stats().bytesUploaded; // a running total
    frameBytesUploaded_ = uploaded - bytesUploadedBefore_;
    bytesUploadedBefore_ = uploaded;
    scene_ = nullptr;
}

void Renderer::updatePaper() {
    const ParamDecl* decl = frameworkDecl().params.find("substrateTexture");
    std::string file = decl ? paramString(scene_->stylization.params, *decl) : std::string();
    const ParamDecl* kindDecl = frameworkDecl().params.find("substrateKind");
    std::string kind = kindDecl ? paramEnum(scene_->stylization.params, *kindDecl) : std::string();
    // The procedural paper of the chosen kind unless a height map is given (or fails to load).
    std::string source = file.empty() ? "procedural:" + kind : file;
    if (paper_ && source == paperSource_) return;
    Image img;
    if (!file.empty()) {
        try {
            img = loadPaper(file);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "easel: %s; using the procedural paper\n", e.what());
        }
    }
    if (img.pixels.empty()) img = makeProceduralPaper(paperKindFromName(kind));
    std::vector<float> rgba(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4, 1.0f);
    for (size_t i = 0, n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height); i < n; ++i)
        for (size_t c = 0; c < 3; ++c) rgba[i * 4 + c] = img.pixels[i * 3 + c];
    paper_ = gpu::Texture2D(img.width, img.height, gpu::Format::RGBA8, true);
    paper_.setWrap(GL_REPEAT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    paper_.upload(rgba.data(), GL_RGBA, GL_FLOAT);
    paperSource_ = source;
}

std::optional<float> Renderer::numberUniform(const ParamDecl& d) const {
    if (d.type != ParamType::Float && d.type != ParamType::Int) return std::nullopt;
    double v = paramNumber(scene_->stylization.params, d);
    if (d.scalesWithRenderScale) v *= renderScale_;
    return static_cast<float>(v);
}

void Renderer::bakeParameters(const PassDecl& pass, std::vector<std::string>& defines) {
    if (bakePolicy_ == BakePolicy::Off) return;
    const std::vector<std::string>& names = shaders_.bakeableUniforms(pass.shader);
    if (names.empty()) return;
    const std::string where = pass.name + " " + pass.shader; // styles share pass names, not shaders
    std::map<std::string, Held>& held = held_[where];
    std::vector<std::string> baked;
    for (const std::string& u : names) {
        const ParamDecl* d = findParam(*style_, u.substr(2));
        const std::optional<float> v = d ? numberUniform(*d) : std::nullopt;
        if (!v || !std::isfinite(*v)) continue;
        auto it = held.find(u);
        const bool same =
            it != held.end() && std::bit_cast<uint32_t>(it->second.value) == std::bit_cast<uint32_t>(*v);
        if (!same) held[u] = {*v, frames_};
        if (bakePolicy_ == BakePolicy::WhenHeld && (!same || it->second.since == frames_)) {
            // It changed this frame: a uniform, baked next frame if it holds and the pass has room.
            parametersHeldBack_ += bakedSets_[where].size() < kMaxBakedVariants ? 1 : 0;
            continue;
        }
        // Nine significant digits give back the same float, which the shader converts with float().
        char text[32];
        std::snprintf(text, sizeof text, "%.9g", static_cast<double>(*v));
        baked.push_back("BAKED_" + u + "=" + text);
    }
    if (baked.empty()) return;
    std::string key;
    for (const auto& b : baked) key += b + " ";
    std::set<std::string>& sets = bakedSets_[where];
    if (!sets.count(key)) {
        if (sets.size() >= kMaxBakedVariants) return; // values that keep changing: uniforms from now on
        sets.insert(key);
    }
    defines.insert(defines.end(), baked.begin(), baked.end());
    parametersBaked_ += baked.size();
}

void Renderer::setParameters(const gpu::Program& program) const {
    const ParamValues& values = scene_->stylization.params;
    auto apply = [&](const ParamDecl& d) {
        std::string u = "u_" + d.name;
        if (!program.has(u)) return;
        switch (d.type) {
        case ParamType::Float:
        case ParamType::Int:
            program.set(u, *numberUniform(d));
            break;
        case ParamType::Bool:
            program.set(u, paramBool(values, d) ? 1 : 0);
            break;
        case ParamType::Color:
            program.set(u, paramColor(values, d));
            break;
        case ParamType::Enum: {
            std::string s = paramEnum(values, d);
            auto it = std::find(d.options.begin(), d.options.end(), s);
            program.set(u, static_cast<int>(it == d.options.end() ? 0 : it - d.options.begin()));
            break;
        }
        case ParamType::String:
            break;
        }
    };
    for (const auto& d : frameworkDecl().params.decls()) apply(d);
    for (const auto& d : style_->params.decls()) apply(d);
}

void Renderer::runFullscreen(const PassDecl& pass, PassContext& ctx) {
    std::vector<std::string> defines = pass.defines;
    if (pass.enabledBy == "antiAliasing" && quality_.antiAliasing == AntiAliasingMode::Fast)
        defines.push_back("FAST");
    // A pass that writes at another size than the internal targets' (the output at a render scale other
    // than 1) resamples them; at scale 1 it reads them texel for texel.
    if (!(ctx.extent == graph_.scaledExtent())) defines.push_back("RESAMPLE");
    // The code of a control channel's effect only when something in the scene drives it.
    for (ControlChannel c : pass.controls)
        if (live_.test(static_cast<size_t>(c.index()))) defines.push_back("LIVE_" + controlDefineStem(c));
    // Parameters that hold still are compiled in (setBakePolicy).
    bakeParameters(pass, defines);
    const gpu::Program* prog = shaders_.program(kFullscreenVs, pass.shader, defines);
    if (!prog) return; // never compiled: the diagnostic is shown; the target keeps its last contents
    prog->use();
    int unit = 0;
    for (const auto& [name, tex] : ctx.inputs) {
        if (!tex) continue;
        tex->bind(unit);
        prog->set("u_" + name, unit);
        ++unit;
    }
    if (prog->has("u_paper")) {
        paper_.bind(unit);
        prog->set("u_paper", unit);
        ++unit;
    }
    prog->set("u_targetSize", glm::vec2(ctx.extent.width, ctx.extent.height));
    prog->set("u_renderScale", renderScale_);
    prog->set("u_invProjection", glm::inverse(camera_.projection));
    prog->set("u_depthRange", depthRange_);
    prog->set("u_substrateOffset", glm::vec2(0.0f));
    if (prog->has("u_paperAnchor")) {
        // Camera-following paper (substrateMotion = camera): pinned to the plane through the world origin.
        const glm::vec2 size(ctx.extent.width, ctx.extent.height);
        const PaperPlacement at = cameraPaperPlacement(camera_, size);
        prog->set("u_paperAnchor", at.valid ? at.anchorPx : 0.5f * size);
        prog->set("u_paperPixelsPerUnit", at.valid ? at.pixelsPerUnit : 0.0f);
        prog->set("u_paperTexelsPerUnit", kPaperTexelsPerUnit);
    }
    setParameters(*prog);
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

const gpu::Texture2D& Renderer::present(const DebugView& view, const EditorOverlay* editorOverlay) {
    if (!present_ || present_.width() != viewport_.width || present_.height() != viewport_.height) {
        present_ = gpu::Texture2D(viewport_.width, viewport_.height, gpu::Format::RGBA8, true);
        presentFbo_.attachColor(0, present_);
        presentFbo_.setDrawBuffers(1);
    }
    // A target of the graph that is not held (its texture was reused later in the frame: it was not kept)
    // shows as grey, never as the data of the target that reused it.
    const gpu::Texture2D* src =
        graph_.has(view.target) ? graph_.target(view.target) : graph_.target("output");
    const gpu::Program* prog = shaders_.program(kFullscreenVs, "debug/present.frag");
    presentFbo_.bind();
    glViewport(0, 0, viewport_.width, viewport_.height);
    if (!prog || !src) {
        const float grey[4] = {0.3f, 0.3f, 0.3f, 1.0f};
        glClearBufferfv(GL_COLOR, 0, grey);
    } else {
        prog->use();
        src->bind(0);
        prog->set("u_source", 0);
        prog->set("u_targetSize", glm::vec2(viewport_.width, viewport_.height));
        prog->set("u_channelMask", glm::vec4(view.channels));
        prog->set("u_negative", view.negative ? 1 : 0);
        prog->set("u_toSrgb", view.toSrgb ? 1 : 0);
        prog->set("u_lab", view.lab ? 1 : 0);
        prog->set("u_isDepth", src->format() == gpu::Format::Depth32F ? 1 : 0);
        prog->set("u_exposure", view.exposure);
        // The view transform: for colour images shown as colour (not a channel, sign or Lab view).
        bool colour = false;
        for (const auto& t : graph_.targets())
            if (t.name == (graph_.has(view.target) ? view.target : std::string("output")))
                colour = t.kind == TargetKind::Colour;
        const bool viewLut = viewLut_ && colour && !view.negative && !view.lab && !view.toSrgb &&
                             view.channels.r && view.channels.g && view.channels.b;
        prog->set("u_viewLut", viewLut ? 1 : 0);
        // Its own unit even when off: two samplers of different types on one unit fail the draw.
        prog->set("u_viewLutTexture", 2);
        if (viewLut) {
            viewLut_.bind(2);
            prog->set("u_viewLutSize", static_cast<float>(viewLut_.size()));
        }
        const gpu::Texture2D* overlay =
            view.overlayTarget.empty() ? nullptr : graph_.target(view.overlayTarget);
        prog->set("u_overlay", overlay ? 1 : 0);
        if (overlay) {
            overlay->bind(1);
            prog->set("u_overlaySource", 1);
            prog->set("u_overlayComponent", std::clamp(view.overlayComponent, 0, 2));
        }
        glBindVertexArray(emptyVao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    if (editorOverlay && editorOverlay->scene) {
        if (editorOverlay->proxies) drawProxyOverlay(*editorOverlay->scene);
        if (!editorOverlay->selection.empty())
            drawSelectionOutline(*editorOverlay->scene, editorOverlay->selection);
    }
    if (!editorOverlay || editorOverlay->selection.empty()) {
        // Nothing selected: no mask. The framebuffer goes first: a texture deleted while attached to a
        // framebuffer that is not bound keeps its storage until it is detached.
        selectionFbo_ = gpu::Framebuffer();
        selectionMask_ = gpu::Texture2D();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return present_;
}

template <class KeepNode, class KeepPrimitive>
void Renderer::drawNodes(const Scene& scene, const gpu::Program& prog, KeepNode keepNode,
                         KeepPrimitive keepPrimitive) {
    const auto world = scene.worldMatrices();
    const glm::mat4 viewProj = camera_.projection * camera_.view;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (!node.visible || node.mesh < 0 || static_cast<size_t>(node.mesh) >= scene.meshes.size()) continue;
        if (!keepNode(static_cast<int>(n))) continue;
        for (const Primitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
            if (!keepPrimitive(p)) continue;
            GpuPrimitive& g = meshes_.get(p);
            if (g.indexCount == 0) continue;
            prog.set("u_modelViewProj", viewProj * world[n]);
            g.vao.bind();
            glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
        }
    }
    glBindVertexArray(0);
}

void Renderer::drawSelectionOutline(const Scene& scene, const std::vector<int>& selection) {
    const gpu::Program* maskProg = shaders_.program("debug/proxy_overlay.vert", "debug/selection_mask.frag");
    const gpu::Program* outlineProg = shaders_.program(kFullscreenVs, "debug/selection_outline.frag");
    if (!maskProg || !outlineProg) return;
    if (!selectionMask_ || selectionMask_.width() != viewport_.width ||
        selectionMask_.height() != viewport_.height) {
        selectionMask_ = gpu::Texture2D(viewport_.width, viewport_.height, gpu::Format::R16F, false);
        if (!selectionFbo_) selectionFbo_ = gpu::Framebuffer::create();
        selectionFbo_.attachColor(0, selectionMask_);
        selectionFbo_.setDrawBuffers(1);
    }
    selectionFbo_.bind();
    glViewport(0, 0, viewport_.width, viewport_.height);
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, zero);
    maskProg->use();
    drawNodes(
        scene, *maskProg, [&](int n) { return std::binary_search(selection.begin(), selection.end(), n); },
        [](const Primitive&) { return true; });
    presentFbo_.bind();
    glViewport(0, 0, viewport_.width, viewport_.height);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    outlineProg->use();
    selectionMask_.bind(0);
    outlineProg->set("u_mask", 0);
    outlineProg->set("u_texel", glm::vec2(1.0f / static_cast<float>(viewport_.width),
                                          1.0f / static_cast<float>(viewport_.height)));
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
}

void Renderer::drawProxyOverlay(const Scene& scene) {
    const gpu::Program* prog = shaders_.program("debug/proxy_overlay.vert", "debug/proxy_overlay.frag");
    if (!prog) return;
    prog->use();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    drawNodes(
        scene, *prog, [](int) { return true; },
        [&](const Primitive& p) {
            return p.material >= 0 && static_cast<size_t>(p.material) < scene.materials.size() &&
                   scene.materials[static_cast<size_t>(p.material)].kind == MaterialKind::Proxy;
        });
    glDisable(GL_BLEND);
}

namespace {
Image toImage(const gpu::Texture2D& tex) {
    Image img;
    img.width = tex.width();
    img.height = tex.height();
    img.channels = 4;
    std::vector<float> raw = tex.readRGBA();
    img.pixels.resize(raw.size());
    const size_t row = static_cast<size_t>(img.width) * 4;
    for (int y = 0; y < img.height; ++y) // GL rows start at the bottom
        std::copy_n(raw.data() + static_cast<size_t>(img.height - 1 - y) * row, row,
                    img.pixels.data() + static_cast<size_t>(y) * row);
    return img;
}
} // namespace

Image Renderer::readTarget(const std::string& name) const {
    if (!graph_.has(name))
        throw std::runtime_error("no render target named '" + name + "' in style '" + styleName_ + "'");
    const gpu::Texture2D* tex = graph_.target(name);
    if (!tex)
        throw std::runtime_error("render target '" + name + "' was not kept: '" + graph_.overwrittenBy(name) +
                                 "' reused its texture later in the frame (keep it with keepTargets before "
                                 "rendering)");
    return toImage(*tex);
}

void Renderer::setViewTransform(const std::vector<float>& lut, int size) {
    viewLut_ = size > 0 ? gpu::Texture3D(size, lut) : gpu::Texture3D();
}

Image Renderer::readPresented() const {
    if (!present_) throw std::runtime_error("nothing has been presented yet");
    return toImage(present_);
}

} // namespace easel::render
