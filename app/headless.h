#pragma once
#include "gpu/context.h"
#include "options.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <memory>
#include <string>
#include <vector>

namespace easel::app {

// What `render`, sequences and `bench` share: the scene with its overrides, a headless context, a renderer.
struct Headless {
    explicit Headless(const Options& o);
    Scene scene;
    std::unique_ptr<gpu::Context> context;
    gpu::ShaderLibrary shaders;
    render::Renderer renderer;
    std::string qualityLevel; // the measured level applied (empty: the scene's own settings)
};

// The quality level `o.quality` names (render: Final unless given; "none" = the scene's settings), read
// from presets/quality/<style>.json: sets the renderer's settings and, unless --scale is given, the scene's
// renderScale. Returns the level's name, or empty when none applies. Throws when a level was asked for by
// name and the style has no measured levels.
std::string applyQualityLevel(const Options& o, Scene& scene, render::Renderer& renderer);
// Light nodes in the scene.
int sceneLightCount(const Scene& scene);

// The camera of node `cameraNode` (app/shot.h, resolveCameraNode) or, for -1, the scene's first camera,
// or else one framing the whole scene.
ViewCamera cameraFor(const Scene& scene, int w, int h, int cameraNode = -1);
// Throws (after printing the compiler logs) when a shader failed to compile.
void checkShaders(const gpu::ShaderLibrary& shaders);
// Throws listing the available targets when the graph has no target `name`.
void checkTarget(const render::Renderer& renderer, const std::string& name);
bool isDisplayTarget(const render::PassGraph& graph, const std::string& name);

// What `easel render` does to the scene and the renderer before it renders (Headless runs it): the
// --all-controls and --no-bake switches, --preset, --material-preset, --style and --param, the check that
// the style exists, --animation (the clips that play) and --camera, the quality level. Returns the level
// applied (empty: none).
std::string prepareRender(const Options& o, Scene& scene, render::Renderer& renderer);
// One still as `easel render` renders it (the camera cameraFor gives, parameters baked, two frames: the
// second has a valid previous-frame depth and velocity; shaders and targets checked). Returns `targets`
// read back at the delivery size (app/aov.h), in order.
std::vector<Image> renderStill(const Options& o, const Scene& scene, gpu::ShaderLibrary& shaders,
                               render::Renderer& renderer, const std::vector<std::string>& targets);
// Writes the renderer's last frame of o.target to o.output as `easel render` does (app/delivery.h: the
// delivery size, the output colour transform, metadata): PNG or EXR by the extension, with a warning when
// PNG clamps a float target.
// `sceneDigest`: as SequenceHooks::sceneDigest (app/sequence.h).
void writeStill(const Options& o, const Scene& scene, const render::Renderer& renderer,
                const std::string& sceneDigest = "");

// `easel render`: one frame, headless, written to PNG or EXR. Returns the exit code.
int runRender(const Options& options);
// `easel bench`: per-pass GPU/CPU medians and counts as JSON on stdout. Returns the exit code.
int runBench(const Options& options);
// `easel info` and `easel convert`.
int runInfo(const Options& options);
int runConvert(const Options& options);
} // namespace easel::app
