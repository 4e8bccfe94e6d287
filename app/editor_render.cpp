#include "editor_window.h"

#include "item_rects.h"

#include "sequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace easel::app {
namespace {

// "m:ss" for the progress bar; "?" before the first frame gives a rate.
std::string minutesSeconds(double seconds) {
    if (!(seconds >= 0.0) || seconds > 1e7) return "?";
    const auto whole = static_cast<long long>(seconds + 0.5);
    return std::to_string(whole / 60) + ":" + (whole % 60 < 10 ? "0" : "") + std::to_string(whole % 60);
}

// The output name with the format's extension (a sequence keeps or gains a #### frame pattern).
std::string withFormat(std::string path, bool exr, bool sequence) {
    namespace fs = std::filesystem;
    fs::path p(path.empty() ? "render.png" : path);
    std::string stem = p.stem().string();
    if (sequence && !hasFramePattern(stem)) stem += ".####";
    if (!sequence) {
        // An image takes the pattern's name without the frame number.
        while (!stem.empty() && (stem.back() == '#' || stem.back() == '.')) stem.pop_back();
        if (stem.empty()) stem = "render";
    }
    return (p.parent_path() / (stem + (exr ? ".exr" : ".png"))).string();
}

} // namespace

void EditorApp::openRenderDialog() {
    if (!showRender_ && !renderJob_) {
        // Defaults: the scene's frame range, the viewport's shape at the command line's default height, next
        // to the scene file.
        const Timeline& t = scene_.timeline;
        renderRequest_.first = t.firstFrame;
        renderRequest_.last = std::max(t.lastFrame, t.firstFrame);
        if (renderPath_[0] == '\0') {
            namespace fs = std::filesystem;
            const fs::path dir = startFolder(); // the scene's folder, else the last used, else home
            const std::string stem = path_.empty() ? "render" : fs::path(path_).stem().string();
            std::snprintf(renderPath_, sizeof renderPath_, "%s",
                          withFormat((dir / stem).string(), renderExr_, renderSequence_).c_str());
        }
    }
    showRender_ = true;
}

void EditorApp::setRenderCamera(RenderRequest& r) const {
    r.cameraNode = -1;
    r.view.reset();
    const int chosen = renderCamera_ >= 0 ? renderCamera_ : lookThrough_;
    if (chosen >= 0 && static_cast<size_t>(chosen) < scene_.nodes.size() &&
        scene_.nodes[static_cast<size_t>(chosen)].camera >= 0)
        r.cameraNode = chosen;
    else
        r.view = camera_;
}

std::string EditorApp::renderCameraLabel(const RenderRequest& r) const {
    if (r.cameraNode >= 0) return "'" + scene_.nodes[static_cast<size_t>(r.cameraNode)].name + "'";
    const bool cameras =
        std::any_of(scene_.nodes.begin(), scene_.nodes.end(), [](const Node& n) { return n.camera >= 0; });
    return cameras ? "the editor's view (pick a scene camera above, or look through one: View > Look through)"
                   : "the editor's view (make a scene camera from it with View > Camera from view)";
}

std::optional<std::string> EditorApp::startRender(const RenderRequest& request) {
    if (renderJob_) return std::string("a render is already running (cancel it first)");
    try {
        renderJob_ = std::make_unique<RenderJob>(shaders_, scene_, request);
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    renderResult_.clear();
    showRender_ = true; // the dialog shows the progress (a script's render too, as the artist would see it)
    setMessage("Rendering " + request.output);
    return std::nullopt;
}

void EditorApp::cancelRender() {
    if (renderJob_) renderJob_->cancel();
}

void EditorApp::stepRender() {
    if (!renderJob_) return;
    if (renderJob_->step()) return;
    const RenderJob& j = *renderJob_;
    renderFailed_ = !j.error().empty();
    const std::string n = std::to_string(j.framesWritten()) + " of " + std::to_string(j.frameCount());
    if (!j.error().empty())
        renderResult_ = "Render failed after " + n + " frames: " + j.error();
    else if (j.cancelled())
        renderResult_ = "Render cancelled: " + n + " frames written, each complete";
    else
        renderResult_ = "Rendered " + n + " frames in " + minutesSeconds(j.elapsedSeconds()) +
                        (j.lastPath().empty() ? "" : ": " + j.lastPath());
    setMessage(renderResult_);
    renderJob_.reset();
    sceneDirty_ = true; // the viewport's renderer shares the shaders: draw it again
}

void EditorApp::drawRenderDialog() {
    if (!showRender_) return;
    if (!ImGui::Begin("Render", &showRender_,
                      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    RenderRequest& r = renderRequest_;
    if (renderJob_) {
        const RenderJob& j = *renderJob_;
        const float fraction =
            j.frameCount() ? static_cast<float>(j.framesWritten()) / static_cast<float>(j.frameCount())
                           : 0.0f;
        const std::string label = "frame " + std::to_string(std::min(j.framesWritten() + 1, j.frameCount())) +
                                  " of " + std::to_string(j.frameCount()) + " (" +
                                  std::to_string(j.currentFrame()) + "), ETA " +
                                  minutesSeconds(j.etaSeconds());
        ImGui::Text("Rendering %s", j.request().output.c_str());
        ImGui::ProgressBar(fraction, ImVec2(440, 0), label.c_str()); // a fixed width: the window fits it
        ImGui::TextDisabled("elapsed %s; the editor stays live (one frame rendered per UI frame)",
                            minutesSeconds(j.elapsedSeconds()).c_str());
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            cancelRender();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Stops after the frame being written; it completes");
        ImGui::End();
        return;
    }
    bool changedFormat = false;
    changedFormat |= ImGui::RadioButton("Image (current frame)", !renderSequence_) && renderSequence_;
    if (changedFormat) renderSequence_ = false;
    ImGui::SameLine();
    if (ImGui::RadioButton("Sequence", renderSequence_) && !renderSequence_)
        renderSequence_ = true, changedFormat = true;
    int size[2] = {r.width, r.height};
    if (ImGui::InputInt2("Size (pixels)", size)) r.width = size[0], r.height = size[1];
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Width and height of the written frames (--size WxH)");
    const int current = static_cast<int>(std::lround(scene_.timeline.time * scene_.timeline.fps));
    if (renderSequence_) {
        int range[3] = {r.first, r.last, r.step};
        if (ImGui::InputInt3("Frames first, last, step", range))
            r.first = range[0], r.last = range[1], r.step = std::max(range[2], 1);
        if (ImGui::SmallButton("Scene range"))
            r.first = scene_.timeline.firstFrame, r.last = scene_.timeline.lastFrame, r.step = 1;
    } else {
        ImGui::Text("Frame %d (the timeline's current frame)", current);
    }
    // The camera: the viewport's by default (what the artist sees), or any scene camera.
    {
        const bool viewport = renderCamera_ < 0;
        const std::string now =
            viewport ? "Viewport (" +
                           (lookThrough_ >= 0 ? scene_.nodes[static_cast<size_t>(lookThrough_)].name
                                              : std::string("editor view")) +
                           ")"
                     : scene_.nodes[static_cast<size_t>(renderCamera_)].name;
        if (ImGui::BeginCombo("Camera", now.c_str())) {
            if (ImGui::Selectable("Viewport (what the viewport shows)", viewport))
                renderCamera_ = renderCameraIndex_ = -1;
            for (size_t n = 0; n < scene_.nodes.size(); ++n)
                if (scene_.nodes[n].camera >= 0 &&
                    ImGui::Selectable(scene_.nodes[n].name.c_str(), renderCamera_ == static_cast<int>(n)))
                    renderCamera_ = static_cast<int>(n), renderCameraIndex_ = -1;
            ImGui::EndCombo();
        }
        if (renderCamera_ >= static_cast<int>(scene_.nodes.size())) renderCamera_ = -1;
    }
    int format = renderExr_ ? 1 : 0;
    const char* formats[] = {"PNG (8-bit)", "OpenEXR (float, AOV parts)"};
    if (ImGui::Combo("Format", &format, formats, 2)) renderExr_ = format == 1, changedFormat = true;
    if (changedFormat)
        std::snprintf(renderPath_, sizeof renderPath_, "%s",
                      withFormat(renderPath_, renderExr_, renderSequence_).c_str());
    ImGui::InputText("Output", renderPath_, sizeof renderPath_);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("A sequence names its frames with a run of #: shot.####.png -> shot.0007.png");
    if (renderExr_ && ImGui::TreeNode("AOVs (extra EXR parts)")) {
        // The active style's targets, as the viewport's renderer has them.
        for (const auto& t : renderer_.graph().targets()) {
            if (t.name == r.target) continue;
            bool on = std::find(renderAovs_.begin(), renderAovs_.end(), t.name) != renderAovs_.end();
            if (ImGui::Checkbox(t.name.c_str(), &on)) {
                if (on)
                    renderAovs_.push_back(t.name);
                else
                    std::erase(renderAovs_, t.name);
            }
            if (ImGui::IsItemHovered() && !t.description.empty())
                ImGui::SetTooltip("%s", t.description.c_str());
        }
        ImGui::TreePop();
    }
    RenderRequest request = r;
    setRenderCamera(request);
    ImGui::TextDisabled("Renders through %s", renderCameraLabel(request).c_str());
    if (!renderSequence_) request.first = request.last = current, request.step = 1;
    request.output = renderPath_;
    request.aovs = renderExr_ ? renderAovs_ : std::vector<std::string>{};
    const auto problem = checkRenderRequest(request);
    if (problem) ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.4f, 1.0f), "%s", problem->c_str());
    ImGui::BeginDisabled(problem.has_value());
    const bool go = ImGui::Button("Render");
    ui::noteItem("render/go");
    if (go) {
        if (auto err = startRender(request)) renderResult_ = *err;
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled(
        "as: easel render --frames %d-%d:%d --size %dx%d%s", request.first, request.last, request.step,
        request.width, request.height,
        request.cameraNode >= 0
            ? (" --camera '" + scene_.nodes[static_cast<size_t>(request.cameraNode)].name + "'").c_str()
            : " (the editor's view is no scene camera: the command line needs one, View > Camera from view)");
    if (!renderResult_.empty()) ImGui::TextWrapped("%s", renderResult_.c_str());
    ImGui::End();
}

} // namespace easel::app
