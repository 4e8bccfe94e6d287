#include "headless.h"

#include "gpu/context.h"
#include "io/image.h"
#include "io/quality_file.h"
#include "io/scene_io.h"
#include "render/renderer.h"
#include "scene_source.h"
#include "sequence.h"
#include "style/quality_lights.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

namespace easel::app {
namespace {

std::string shaderRoot() {
    return std::string(EASEL_SOURCE_DIR) + "/shaders";
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

Headless::Headless(const Options& o)
    : scene(openScene(o.scene)), context(gpu::createHeadlessContext()), shaders(shaderRoot()),
      renderer(shaders) {
    renderer.setAllControlsLive(o.allControls);
    applyOverrides(scene, o);
    qualityLevel = applyQualityLevel(o, scene, renderer);
}

int sceneLightCount(const Scene& scene) {
    int n = 0;
    for (const auto& node : scene.nodes) n += node.light >= 0 ? 1 : 0;
    return n;
}

std::string applyQualityLevel(const Options& o, Scene& scene, render::Renderer& renderer) {
    std::string name = o.quality;
    if (name.empty() && o.command == Command::Render) name = "Final";
    if (name.empty() || name == "none") return {};
    std::string file;
    auto levels = loadQualityLevels(qualityPresetDir(), scene.stylization.style, &file);
    if (!levels) {
        if (!o.quality.empty())
            throw std::runtime_error("--quality: no measured levels for style '" + scene.stylization.style +
                                     "' in " + qualityPresetDir() +
                                     " (run easel bench --ladder --write-levels)");
        return {};
    }
    const QualityLevel* level = levels->find(name);
    if (!level) throw std::runtime_error("--quality: " + file + " has no level '" + name + "'");
    renderer.setQuality(withSceneLights(level->settings, sceneLightCount(scene)));
    if (o.scale <= 0.0f)
        scene.stylization.params["renderScale"] = static_cast<double>(level->settings.renderScale);
    return level->name;
}

ViewCamera cameraFor(const Scene& scene, int w, int h) {
    if (auto c = firstSceneCamera(scene, w, h)) return *c;
    OrbitCamera orbit = framedCamera(scene);
    float radius = 1.0f;
    if (auto b = scene.bounds()) radius = glm::length(b->max - b->min) * 0.5f;
    return orbit.view(w, h, radius);
}

bool isDisplayTarget(const render::PassGraph& graph, const std::string& name) {
    // The declared format: a precision setting may hold a display target in floats.
    for (const auto& t : frameworkDecl().targets)
        if (t.name == name) return t.format == TargetFormat::RGBA8;
    for (const auto& s : styleDecls())
        for (const auto& t : s.targets)
            if (t.name == name) return t.format == TargetFormat::RGBA8;
    for (const auto& t : graph.targets())
        if (t.name == name) return t.format == TargetFormat::RGBA8;
    return false;
}

void checkShaders(const gpu::ShaderLibrary& shaders) {
    for (const auto& d : shaders.diagnostics())
        std::fprintf(stderr, "easel: shader %s failed:\n%s", d.variant.c_str(), d.log.c_str());
    if (!shaders.diagnostics().empty()) throw std::runtime_error("shaders failed to compile (see above)");
}

void checkTarget(const render::Renderer& renderer, const std::string& name) {
    if (renderer.graph().has(name)) return;
    std::string names;
    for (const auto& t : renderer.graph().targets()) names += (names.empty() ? "" : ", ") + t.name;
    throw std::runtime_error("--target: no target '" + name + "' (available: " + names + ")");
}

int runRender(const Options& o) {
    if (!o.frameSpec.empty() || hasFramePattern(o.output) || !o.aovs.empty()) return runSequence(o);
    Headless h(o);
    Scene& scene = h.scene;
    gpu::ShaderLibrary& shaders = h.shaders;
    render::Renderer& renderer = h.renderer;
    const ViewCamera cam = cameraFor(scene, o.width, o.height);
    renderer.keepTargets({o.target});
    // Two frames: the second has a valid previous-frame depth and velocity.
    renderer.render(scene, cam, {o.width, o.height}, o.scale);
    renderer.render(scene, cam, {o.width, o.height}, o.scale);
    checkShaders(shaders);
    checkTarget(renderer, o.target);
    std::string ext = o.output.size() >= 4 ? o.output.substr(o.output.size() - 4) : "";
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    bool exr = ext == ".exr";
    if (!exr && ext != ".png") throw std::runtime_error("--output: use a .png or .exr file name");
    if (!exr && !isDisplayTarget(renderer.graph(), o.target))
        std::fprintf(
            stderr,
            "easel: warning: '%s' is a float target; PNG clamps it to 0..1 (use .exr to keep values)\n",
            o.target.c_str());
    Image img = renderer.readTarget(o.target);
    writeImage(o.output, img);
    return 0;
}

namespace {

// Times `frames` frames after three warm-up frames: per-pass GPU/CPU medians.
nlohmann::json timeFrames(Headless& h, const Options& o, const ViewCamera& cam, double& gpuTotal,
                          double& fullscreenTotal, double& frameMedian) {
    render::Renderer& renderer = h.renderer;
    const int warmup = 3;
    std::map<std::string, std::vector<double>> gpuMs, cpuMs;
    std::vector<double> frameMs;
    for (int f = 0; f < warmup + o.frames; ++f) {
        auto t0 = std::chrono::steady_clock::now();
        renderer.render(h.scene, cam, {o.width, o.height}, o.scale);
        glFinish();
        auto t1 = std::chrono::steady_clock::now();
        if (f < warmup) continue;
        frameMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        for (const auto& t : renderer.graph().timings()) {
            gpuMs[t.name].push_back(t.gpuMs);
            cpuMs[t.name].push_back(t.cpuMs);
        }
    }
    nlohmann::json passes = nlohmann::json::array();
    gpuTotal = fullscreenTotal = 0.0;
    for (const auto& t : renderer.graph().timings()) {
        double g = median(gpuMs[t.name]);
        const bool ran = t.enabled && !t.skipped;
        gpuTotal += ran ? g : 0.0;
        if (t.name != "scene") fullscreenTotal += ran ? g : 0.0;
        passes.push_back({{"name", t.name},
                          {"enabled", t.enabled},
                          {"skipped", t.skipped},
                          {"gpuMs", g},
                          {"cpuMs", median(cpuMs[t.name])}});
    }
    frameMedian = median(frameMs);
    return passes;
}

} // namespace

int runBench(const Options& o) {
    Headless h(o);
    Scene& scene = h.scene;
    auto& context = h.context;
    gpu::ShaderLibrary& shaders = h.shaders;
    render::Renderer& renderer = h.renderer;
    const ViewCamera cam = cameraFor(scene, o.width, o.height);
    double gpuTotal = 0.0, fullscreenTotal = 0.0, frameMedian = 0.0;
    nlohmann::json passes = timeFrames(h, o, cam, gpuTotal, fullscreenTotal, frameMedian);
    checkShaders(shaders);
    nlohmann::json j;
    j["renderer"] = context->rendererName();
    j["scene"] = o.scene.empty() ? "demo" : o.scene;
    j["triangles"] = scene.triangleCount();
    j["size"] = {o.width, o.height};
    j["renderScale"] = renderer.renderScale();
    j["style"] = renderer.styleName();
    j["quality"] = h.qualityLevel.empty() ? "none" : h.qualityLevel;
    j["precision"] = precisionName(renderer.quality().precision);
    j["antiAliasingMode"] = antiAliasingName(renderer.quality().antiAliasing);
    j["frames"] = o.frames;
    j["passes"] = passes;
    j["gpuMsTotal"] = gpuTotal;
    j["fullscreenMsTotal"] = fullscreenTotal;
    j["frameMs"] = frameMedian;
    nlohmann::json targets = nlohmann::json::array();
    for (const auto& t : renderer.graph().targets())
        targets.push_back({{"name", t.name},
                           {"size", {t.extent.width, t.extent.height}},
                           {"copies", t.copies},
                           {"bytes", t.bytes},
                           {"sharesWith", t.sharesWith}});
    j["targets"] = targets;
    j["targetsAllocated"] = renderer.graph().targets().size();
    j["texturesAllocated"] = renderer.graph().textureCount(); // shared textures counted once
    j["targetBytes"] = renderer.graph().targetBytes();
    j["shaderVariants"] = shaders.variantNames();
    j["shaderVariantsCompiled"] = shaders.variantCount();
    const render::RenderCounts counts = renderer.counts();
    j["liveControls"] = controlNames(renderer.liveControls());
    j["allControls"] = renderer.allControlsLive();
    j["passesSkipped"] = counts.passesSkipped;
    j["uploads"] = {{"primitives", counts.uploads.primitivesUploaded},
                    {"controlRanges", counts.uploads.controlRangeUploads},
                    {"bytes", counts.uploads.bytesUploaded}};
    // The same frame with the framework alone: the style's cost over the whole frame and over the
    // full-screen passes only (on a GPU the scene pass is a smaller share than on a software rasteriser).
    if (renderer.styleName() != "framework") {
        const std::string style = scene.stylization.style;
        scene.stylization.style = "framework";
        double fwGpu = 0.0, fwFullscreen = 0.0, fwFrame = 0.0;
        timeFrames(h, o, cam, fwGpu, fwFullscreen, fwFrame);
        scene.stylization.style = style;
        j["framework"] = {{"gpuMsTotal", fwGpu}, {"fullscreenMsTotal", fwFullscreen}, {"frameMs", fwFrame}};
        j["ratioWholeFrame"] = fwGpu > 0.0 ? gpuTotal / fwGpu : 0.0;
        j["ratioFullscreen"] = fwFullscreen > 0.0 ? fullscreenTotal / fwFullscreen : 0.0;
    }
    std::cout << j.dump(2) << "\n";
    return 0;
}

int runInfo(const Options& o) {
    Scene scene = loadScene(o.scene);
    std::cout << sceneInfo(scene).dump(2) << "\n";
    return 0;
}

int runConvert(const Options& o) {
    Scene scene = loadScene(o.scene);
    saveScene(scene, o.output);
    for (const auto& w : scene.warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
    return 0;
}

} // namespace easel::app
