#include "headless.h"

#include "aov.h"
#include "delivery.h"
#include "shot.h"

#include "gpu/context.h"
#include "io/files.h"
#include "io/image.h"
#include "io/preset/quality_file.h"
#include "io/scene_io.h"
#include "render/renderer.h"
#include "scene/message.h"
#include "scene_source.h"
#include "sequence.h"
#include "style/quality_lights.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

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
    qualityLevel = prepareRender(o, scene, renderer);
}

std::string prepareRender(const Options& o, Scene& scene, render::Renderer& renderer) {
    renderer.setAllControlsLive(o.allControls);
    if (o.noBake) renderer.setBakePolicy(render::Renderer::BakePolicy::Off);
    applyOverrides(scene, o);
    selectAnimations(scene, o.animation);
    (void)resolveCameraNode(scene, o.camera); // a wrong --camera fails before anything renders
    if (!findStyle(scene.stylization.style)) {
        // The scene names a style this build does not have (it loaded with a warning): say where.
        std::string names;
        for (const auto& s : styleDecls()) names += (names.empty() ? "" : ", ") + s.name;
        throw std::runtime_error((o.scene.empty() ? std::string("the demo scene") : o.scene) +
                                 ": /extensions/EASEL_stylization/style: unknown style '" +
                                 quoteExcerpt(scene.stylization.style) + "' (known: " + names +
                                 "); choose one with --style");
    }
    return applyQualityLevel(o, scene, renderer);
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

ViewCamera cameraFor(const Scene& scene, int w, int h, int cameraNode) {
    if (auto c = cameraNode >= 0 ? nodeCamera(scene, cameraNode, w, h) : firstSceneCamera(scene, w, h)) {
        // Said once per problem: a sequence asks for the camera at every frame.
        static std::mutex mutex;
        static std::set<std::string> said;
        if (auto why = degenerateCamera(*c)) {
            std::lock_guard<std::mutex> lock(mutex);
            if (said.insert(*why).second)
                std::fprintf(
                    stderr,
                    "easel: warning: the scene's camera cannot show anything: %s; the render is blank\n",
                    why->c_str());
        }
        return *c;
    }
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

std::vector<Image> renderStill(const Options& o, const Scene& scene, gpu::ShaderLibrary& shaders,
                               render::Renderer& renderer, const std::vector<std::string>& targets) {
    const ViewCamera cam = cameraFor(scene, o.width, o.height, resolveCameraNode(scene, o.camera));
    renderer.keepTargets({targets.begin(), targets.end()});
    // One frame's parameters: compiled in from the first frame, not after it (Renderer::setBakePolicy).
    if (!o.noBake) renderer.setBakePolicy(render::Renderer::BakePolicy::Always);
    // Two frames: the second has a valid previous-frame depth and velocity.
    renderer.render(scene, cam, {o.width, o.height}, o.scale);
    renderer.render(scene, cam, {o.width, o.height}, o.scale);
    checkShaders(shaders);
    for (const auto& t : targets) checkTarget(renderer, t);
    std::vector<Image> images;
    for (const auto& t : targets) images.push_back(deliveredTarget(renderer, t));
    return images;
}

int runRender(const Options& o) {
    if (!o.frameSpec.empty() || hasFramePattern(o.output) || !o.aovs.empty()) return runSequence(o);
    Headless h(o);
    (void)renderStill(o, h.scene, h.shaders, h.renderer, {o.target});
    writeStill(o, h.scene, h.renderer);
    return 0;
}

void writeStill(const Options& o, const Scene& scene, const render::Renderer& renderer,
                const std::string& sceneDigest) {
    const std::string ext = lowerExtension(o.output);
    bool exr = ext == ".exr";
    if (!exr && ext != ".png") throw std::runtime_error("--output: use a .png or .exr file name");
    if (!exr && !isDisplayTarget(renderer.graph(), o.target))
        std::fprintf(
            stderr,
            "easel: warning: '%s' is a float target; PNG clamps it to 0..1 (use .exr to keep values)\n",
            o.target.c_str());
    const FrameWriter writer(o, scene.stylization.style, sceneDigest);
    const int frame = static_cast<int>(std::lround(scene.timeline.time * scene.timeline.fps));
    writer.capture(renderer, scene, frame, o.output, {})();
}

namespace {

// One renderer and the scene it draws, timed by timeFrames.
struct Timed {
    render::Renderer& renderer;
    const Scene& scene;
    std::map<std::string, std::vector<double>> gpuMs, cpuMs;
    std::vector<double> frameMs;
    double gpuTotal = 0.0, fullscreenTotal = 0.0, frameMedian = 0.0;
    nlohmann::json passes = nlohmann::json::array();
};

// Times `frames` frames of each renderer after three warm-up frames, one frame of each in turn, so that
// every one sees the same machine: a software rasteriser's speed drifts from one second to the next, and
// timing the style's frames before the framework's put that drift into their ratio. Per-pass GPU/CPU
// medians.
void timeFrames(std::vector<Timed*> timed, const Options& o, const ViewCamera& cam) {
    const int warmup = 3;
    for (int f = 0; f < warmup + o.frames; ++f) {
        for (Timed* t : timed) {
            auto t0 = std::chrono::steady_clock::now();
            t->renderer.render(t->scene, cam, {o.width, o.height}, o.scale);
            glFinish();
            auto t1 = std::chrono::steady_clock::now();
            if (f < warmup) continue;
            t->frameMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
            for (const auto& p : t->renderer.graph().timings()) {
                t->gpuMs[p.name].push_back(p.gpuMs);
                t->cpuMs[p.name].push_back(p.cpuMs);
            }
        }
    }
    for (Timed* t : timed) {
        for (const auto& p : t->renderer.graph().timings()) {
            const double g = median(t->gpuMs[p.name]);
            const bool ran = p.enabled && !p.skipped;
            t->gpuTotal += ran ? g : 0.0;
            if (p.name != "scene") t->fullscreenTotal += ran ? g : 0.0;
            t->passes.push_back({{"name", p.name},
                                 {"enabled", p.enabled},
                                 {"skipped", p.skipped},
                                 {"gpuMs", g},
                                 {"cpuMs", median(t->cpuMs[p.name])}});
        }
        t->frameMedian = median(t->frameMs);
    }
}

} // namespace

int runBench(const Options& o) {
    Headless h(o);
    Scene& scene = h.scene;
    auto& context = h.context;
    gpu::ShaderLibrary& shaders = h.shaders;
    render::Renderer& renderer = h.renderer;
    const ViewCamera cam = cameraFor(scene, o.width, o.height);
    // The same frame with the framework alone, in a renderer of its own with the same settings: the
    // style's cost over the whole frame and over the full-screen passes only (on a GPU the scene pass is a
    // smaller share than on a software rasteriser).
    const StyleDecl* style = findStyle(scene.stylization.style);
    const bool compare = style && style->name != "framework";
    Scene frameworkScene;
    std::unique_ptr<render::Renderer> framework;
    Timed styled{renderer, scene, {}, {}, {}};
    std::vector<Timed*> timed{&styled};
    std::unique_ptr<Timed> fw;
    if (compare) {
        frameworkScene = scene;
        frameworkScene.stylization.style = "framework";
        framework = std::make_unique<render::Renderer>(shaders);
        framework->setAllControlsLive(renderer.allControlsLive());
        framework->setBakePolicy(renderer.bakePolicy());
        framework->setQuality(renderer.quality());
        fw = std::make_unique<Timed>(Timed{*framework, frameworkScene, {}, {}, {}});
        timed.push_back(fw.get());
    }
    timeFrames(timed, o, cam);
    const double gpuTotal = styled.gpuTotal, fullscreenTotal = styled.fullscreenTotal;
    nlohmann::json passes = styled.passes;
    const double frameMedian = styled.frameMedian;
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
    j["parametersBaked"] = counts.parametersBaked;
    j["uploads"] = {{"primitives", counts.uploads.primitivesUploaded},
                    {"controlRanges", counts.uploads.controlRangeUploads},
                    {"bytes", counts.uploads.bytesUploaded}};
    if (fw) {
        j["framework"] = {{"gpuMsTotal", fw->gpuTotal},
                          {"fullscreenMsTotal", fw->fullscreenTotal},
                          {"frameMs", fw->frameMedian},
                          {"passes", fw->passes}};
        j["ratioWholeFrame"] = fw->gpuTotal > 0.0 ? gpuTotal / fw->gpuTotal : 0.0;
        j["ratioFullscreen"] = fw->fullscreenTotal > 0.0 ? fullscreenTotal / fw->fullscreenTotal : 0.0;
    }
    std::cout << j.dump(2) << "\n";
    return 0;
}

int runInfo(const Options& o) {
    Scene scene = loadScene(o.scene);
    nlohmann::json info = sceneInfo(scene);
    // What `easel render` renders of it: the default camera, clip and frame range (app/shot.h).
    Scene shot = scene;
    selectAnimations(shot, o.animation);
    const auto [first, last] = defaultFrameRange(shot);
    info["timeline"]["renderRange"] = {first, last};
    info["timeline"]["renderClip"] =
        shot.animations.empty() ? nlohmann::json(nullptr) : nlohmann::json(shot.animations.front().name);
    std::cout << info.dump(2) << "\n";
    return 0;
}

int runConvert(const Options& o) {
    Scene scene = loadScene(o.scene);
    saveScene(scene, o.output);
    for (const auto& w : scene.warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
    return 0;
}

} // namespace easel::app
