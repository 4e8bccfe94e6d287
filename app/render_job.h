#pragma once
// A render from the editor (File > Render, the script op "render"): an image or a frame sequence of a copy
// of the open scene, rendered by the code `easel render` uses (the same quality level, camera, per-frame key
// and animation evaluation, warm-up frame and writers), one renderer call per step() so that the window stays
// live. The open scene is not touched: rendering is no edit and leaves the history alone.
#include "gpu/shader_library.h"
#include "options.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace easel {
class Editor;
}

namespace easel::app {

class FrameWriter;

struct RenderRequest {
    int width = 960, height = 540;
    // Frames first..last (step): one frame for an image. The output needs a #### frame pattern when more
    // than one frame is rendered.
    int first = 1, last = 1, step = 1;
    std::string output;            // .png or .exr
    std::string target = "output"; // the image written (the first part of an EXR)
    std::vector<std::string> aovs; // further targets as parts of a multi-part EXR ("all" = every target)
    // The camera: a scene camera node (evaluated per frame), else `view` (the editor's orbit view, the same
    // for every frame), else as `easel render` picks one (the scene's first camera, or one framing it).
    int cameraNode = -1;
    std::optional<OrbitCamera> view;
};

// The request's problem in one line ("output: ..."), or nullopt when it can be rendered.
std::optional<std::string> checkRenderRequest(const RenderRequest& r);
// As `easel render` would be asked for the same frames (for the options that matter to the image).
Options renderOptions(const RenderRequest& r);

class RenderJob {
  public:
    // Copies `scene`; throws std::runtime_error naming the field on a bad request.
    RenderJob(gpu::ShaderLibrary& shaders, const Scene& scene, const RenderRequest& request);
    ~RenderJob();
    RenderJob(const RenderJob&) = delete;
    RenderJob& operator=(const RenderJob&) = delete;

    // One renderer call (a frame, or the warm-up frame before it); a finished frame is read back and
    // written on a worker thread while the next one renders. Returns false once the job is over (done,
    // cancelled or failed); then every frame it wrote is complete on disk.
    bool step();
    // Stops after the frame being written (which completes); no further frame starts.
    void cancel();
    // Waits for the write in flight.
    void finish();

    bool running() const { return !over_; }
    bool cancelled() const { return cancelled_; }
    const std::string& error() const { return error_; }
    size_t framesWritten() const { return written_; }
    size_t frameCount() const { return frames_.size(); }
    int currentFrame() const; // the frame number being rendered (or the last one)
    double elapsedSeconds() const;
    double etaSeconds() const; // NaN until a frame is written
    const std::string& lastPath() const { return lastPath_; }
    const RenderRequest& request() const { return request_; }

  private:
    void settle(); // waits for the write in flight and counts it
    RenderRequest request_;
    std::unique_ptr<Scene> scene_;
    std::unique_ptr<Editor> editor_;
    render::Renderer renderer_;
    gpu::ShaderLibrary& shaders_;
    std::vector<int> frames_;
    size_t next_ = 0;             // index of the frame to render next
    std::optional<int> previous_; // the frame the renderer's history holds
    bool sceneCamera_ = false;
    ViewCamera framed_;
    std::vector<std::string> targets_; // AOV parts (empty: one image of the target)
    std::unique_ptr<FrameWriter> writer_;
    bool checked_ = false;
    std::future<void> writing_;
    std::string writingPath_, lastPath_;
    size_t written_ = 0;
    bool over_ = false, cancelled_ = false;
    std::string error_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

} // namespace easel::app
