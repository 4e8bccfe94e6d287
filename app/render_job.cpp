#include "render_job.h"

#include "aov.h"
#include "delivery.h"
#include "edit/editor.h"
#include "headless.h"
#include "io/files.h"
#include "io/image.h"
#include "sequence.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace easel::app {
namespace {} // namespace

std::optional<std::string> checkRenderRequest(const RenderRequest& r) {
    if (r.width < 1 || r.height < 1 || r.width > 16384 || r.height > 16384)
        return "size: " + std::to_string(r.width) + " x " + std::to_string(r.height) +
               " is outside 1..16384 pixels";
    if (r.step < 1) return "frames: the step must be at least 1, got " + std::to_string(r.step);
    if (r.last < r.first)
        return "frames: the last frame " + std::to_string(r.last) + " comes before the first " +
               std::to_string(r.first);
    if (static_cast<long>(r.last) - r.first > 1000000)
        return std::string("frames: more than a million frames");
    const std::string ext = lowerExtension(r.output);
    if (r.output.empty()) return std::string("output: no file name");
    if (ext != ".png" && ext != ".exr") return "output: '" + r.output + "' is not a .png or .exr file name";
    if (!r.aovs.empty() && ext != ".exr")
        return std::string("AOVs: they are the parts of a multi-part EXR; name an .exr output");
    if (r.last > r.first && !hasFramePattern(r.output))
        return "output: a sequence needs a frame-number pattern in '" + r.output + "', e.g. shot.####.png";
    return std::nullopt;
}

Options renderOptions(const RenderRequest& r) {
    Options o;
    o.command = Command::Render;
    o.width = r.width;
    o.height = r.height;
    o.output = r.output;
    o.target = r.target;
    o.aovs = r.aovs;
    o.frameSpec = std::to_string(r.first) + "-" + std::to_string(r.last) + ":" + std::to_string(r.step);
    return o;
}

RenderJob::RenderJob(gpu::ShaderLibrary& shaders, const Scene& scene, const RenderRequest& request)
    : request_(request), scene_(std::make_unique<Scene>(scene)), renderer_(shaders), shaders_(shaders) {
    if (auto e = checkRenderRequest(request)) throw std::runtime_error(*e);
    // As `easel render`: the Final quality level of the style (when measured), the scene's camera (evaluated
    // per frame) or else one framing the scene as it is now, the same for every frame.
    applyQualityLevel(renderOptions(request), *scene_, renderer_);
    frames_ = FrameRange{request.first, request.last, request.step}.frames();
    if (request.cameraNode >= 0 && !nodeCamera(*scene_, request.cameraNode, 1, 1))
        throw std::runtime_error("camera: node " + std::to_string(request.cameraNode) + " holds no camera");
    sceneCamera_ = request.cameraNode >= 0 ||
                   (!request.view && firstSceneCamera(*scene_, request.width, request.height).has_value());
    if (request.view && request.cameraNode < 0) {
        const auto b = scene_->bounds();
        const float radius = b ? std::max(glm::length(b->max - b->min) * 0.5f, 1e-6f) : 1.0f;
        framed_ = request.view->view(request.width, request.height, radius);
    } else {
        framed_ = cameraFor(*scene_, request.width, request.height, request.cameraNode);
    }
    editor_ = std::make_unique<Editor>(*scene_);
    Options written = renderOptions(request);
    if (request.cameraNode >= 0) written.camera = scene_->nodes[static_cast<size_t>(request.cameraNode)].name;
    writer_ = std::make_unique<FrameWriter>(written, scene_->stylization.style, sceneContentDigest(*scene_));
    const auto parent = std::filesystem::path(request.output).parent_path();
    if (!parent.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(parent, ec);
        if (ec)
            throw std::runtime_error("output: cannot create the folder '" + parent.string() + "' (" +
                                     ec.message() + ")");
    }
}

RenderJob::~RenderJob() {
    if (writing_.valid()) writing_.wait(); // a frame on disk is always complete
}

int RenderJob::currentFrame() const {
    if (frames_.empty()) return 0;
    return frames_[std::min(next_, frames_.size() - 1)];
}

double RenderJob::elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

double RenderJob::etaSeconds() const {
    if (written_ == 0) return NAN;
    return elapsedSeconds() / static_cast<double>(written_) * static_cast<double>(frames_.size() - written_);
}

void RenderJob::settle() {
    if (!writing_.valid()) return;
    auto w = std::move(writing_);
    w.get(); // rethrows the writer's failure
    ++written_;
    lastPath_ = writingPath_;
}

void RenderJob::cancel() {
    cancelled_ = true;
}

void RenderJob::finish() {
    while (step()) {
    }
}

bool RenderJob::step() {
    if (over_) return false;
    try {
        if (cancelled_ || next_ >= frames_.size()) {
            settle();
            over_ = true;
            return false;
        }
        const int f = frames_[next_];
        auto renderAt = [&](int frame) {
            evaluateFrame(*editor_, renderer_, frame);
            const ViewCamera cam =
                sceneCamera_ ? cameraFor(*scene_, request_.width, request_.height, request_.cameraNode)
                             : framed_;
            renderer_.render(*scene_, cam, {request_.width, request_.height});
            previous_ = frame;
        };
        // The warm-up frame (its own step): the renderer's history is that of the frame before, so a frame
        // comes out as `easel render` makes it, alone or in a sequence.
        if (previous_ != f - 1) {
            renderAt(f - 1);
            return true;
        }
        renderAt(f);
        if (!checked_) {
            checkShaders(shaders_);
            checkTarget(renderer_, request_.target);
            if (!request_.aovs.empty())
                targets_ = aovTargets(renderer_.graph(), request_.target, request_.aovs);
            checked_ = true;
        }
        // The previous frame's write completes first; this one's is encoded and written on a worker while
        // the next frame renders (reading the targets back stays here, on the GL thread).
        settle();
        const std::string path = framePath(request_.output, f);
        writing_ = std::async(std::launch::async, writer_->capture(renderer_, *scene_, f, path, targets_));
        writingPath_ = path;
        ++next_;
        return true;
    } catch (const std::exception& e) {
        error_ = e.what();
        if (writing_.valid()) writing_.wait();
        over_ = true;
        return false;
    }
}

} // namespace easel::app
