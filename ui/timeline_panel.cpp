#include "timeline_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace easel {
namespace {

// Frames that carry a paint key on any primitive of the selection.
std::set<int> paintKeyFrames(const Editor& editor, const Scene& scene) {
    std::set<int> frames;
    const double fps = std::max(scene.timeline.fps, 1e-3);
    for (const auto& t : editor.selectedPrimitives()) {
        if (t.mesh < 0 || static_cast<size_t>(t.mesh) >= scene.meshes.size()) continue;
        const auto& prims = scene.meshes[static_cast<size_t>(t.mesh)].primitives;
        if (t.primitive < 0 || static_cast<size_t>(t.primitive) >= prims.size()) continue;
        for (const auto& map : prims[static_cast<size_t>(t.primitive)].keys.maps)
            for (const auto& k : map) frames.insert(static_cast<int>(std::lround(k.time * fps)));
    }
    return frames;
}

// Frames that carry a key of the parameter offered for keying (the last one edited).
std::set<int> paramKeyFrames(const Scene& scene, const std::string& target, const std::string& param) {
    std::set<int> frames;
    const double fps = std::max(scene.timeline.fps, 1e-3);
    for (const auto& t : scene.paramTracks)
        if (t.target == target && t.param == param)
            for (const auto& k : t.keys) frames.insert(static_cast<int>(std::lround(k.time * fps)));
    return frames;
}

// Keeps the next item of `width` on this row when it fits, else starts a new row (narrow windows).
void sameLineIfFits(float width) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label).x + ImGui::GetStyle().FramePadding.x * 2.0f;
}

} // namespace

bool TimelinePanel::advance(Editor& editor, double seconds) {
    if (!playing_) return false;
    Timeline& tl = editor.scene().timeline;
    accumulated_ += seconds;
    const double frameTime = 1.0 / std::max(tl.fps, 1e-3);
    if (accumulated_ < frameTime) return true;
    int steps = static_cast<int>(accumulated_ / frameTime);
    accumulated_ -= steps * frameTime;
    double frame = std::round(tl.time * tl.fps) + steps;
    if (frame > tl.lastFrame) frame = tl.firstFrame; // loop
    editor.setFrame(frame);
    return true;
}

void TimelinePanel::draw(Editor& editor, const std::string& paramTarget, const std::string& paramName) {
    Scene& scene = editor.scene();
    Timeline& tl = scene.timeline;
    int frame = static_cast<int>(std::lround(tl.time * tl.fps));
    if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_, accumulated_ = 0.0;
    ImGui::SameLine();
    if (ImGui::Button("|<")) editor.setFrame(tl.firstFrame);
    ImGui::SameLine();
    if (ImGui::Button("<")) editor.setFrame(std::max(frame - 1, tl.firstFrame));
    ImGui::SameLine();
    if (ImGui::Button(">")) editor.setFrame(std::min(frame + 1, tl.lastFrame));
    ImGui::SameLine();
    if (ImGui::Button(">|")) editor.setFrame(tl.lastFrame);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderInt("##frame", &frame, tl.firstFrame, std::max(tl.lastFrame, tl.firstFrame + 1),
                         "frame %d"))
        editor.setFrame(frame);
    // Key marks under the slider: paint keys of the selection (amber, below) and keys of the parameter
    // offered for keying (cyan, above).
    const std::set<int> keyed = paintKeyFrames(editor, scene);
    const std::set<int> paramKeyed =
        paramName.empty() ? std::set<int>{} : paramKeyFrames(scene, paramTarget, paramName);
    if (!keyed.empty() || !paramKeyed.empty()) {
        ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
        ImDrawList* dl = ImGui::GetWindowDrawList();
        float span = static_cast<float>(std::max(tl.lastFrame - tl.firstFrame, 1));
        auto xOf = [&](int f) { return lo.x + (hi.x - lo.x) * static_cast<float>(f - tl.firstFrame) / span; };
        for (int f : keyed) {
            float x = xOf(f);
            dl->AddTriangleFilled(ImVec2(x - 4, hi.y), ImVec2(x + 4, hi.y), ImVec2(x, hi.y - 6),
                                  IM_COL32(255, 200, 60, 255));
        }
        for (int f : paramKeyed) {
            float x = xOf(f);
            dl->AddTriangleFilled(ImVec2(x - 4, lo.y), ImVec2(x, lo.y + 6), ImVec2(x + 4, lo.y),
                                  IM_COL32(80, 220, 255, 255));
        }
    }
    // Range and rate are edited in place and become one undo step when the field is left (Enter, Tab,
    // click away), as sliders do.
    if (!editingRange_)
        range_[0] = tl.firstFrame, range_[1] = tl.lastFrame, fps_ = static_cast<float>(tl.fps);
    ImGui::SetNextItemWidth(160);
    ImGui::InputInt2("Range", range_);
    editingRange_ = ImGui::IsItemActive();
    bool commit = ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80);
    ImGui::InputFloat("fps", &fps_, 0, 0, "%.3g");
    editingRange_ = editingRange_ || ImGui::IsItemActive();
    commit = commit || ImGui::IsItemDeactivatedAfterEdit();
    if (commit) {
        auto err = editor.setTimeline(range_[0], std::max(range_[1], range_[0]), fps_);
        message_ = err ? *err : "";
    }
    sameLineIfFits(90);
    const char* interps[] = {"step", "linear", "smooth"};
    ImGui::SetNextItemWidth(90);
    ImGui::Combo("##interp", &interpolation_, interps, 3);
    auto interp = static_cast<Interpolation>(interpolation_);
    sameLineIfFits(buttonWidth("Key paint"));
    if (ImGui::Button("Key paint")) {
        auto err = editor.setPaintKeys(std::nullopt, interp);
        message_ = err ? *err : "";
    }
    sameLineIfFits(buttonWidth("Delete paint key"));
    if (ImGui::Button("Delete paint key")) {
        auto err = editor.deletePaintKeys(std::nullopt);
        message_ = err ? *err : "";
    }
    if (!paramName.empty()) {
        std::string label = "Key " + paramName;
        sameLineIfFits(buttonWidth(label.c_str()));
        if (ImGui::Button(label.c_str())) {
            auto err = editor.setParamKey(paramTarget, paramName, std::nullopt, interp);
            message_ = err ? *err : "";
        }
        sameLineIfFits(buttonWidth("Delete param key"));
        if (ImGui::Button("Delete param key")) {
            auto err = editor.deleteParamKey(paramTarget, paramName);
            message_ = err ? *err : "";
        }
    }
    if (!message_.empty()) {
        sameLineIfFits(ImGui::CalcTextSize(message_.c_str()).x);
        ImGui::TextColored(ImVec4(1, 0.6f, 0.4f, 1), "%s", message_.c_str());
    }
}

} // namespace easel
