#include "timeline_panel.h"

#include "item_rects.h"

#include "scene/keyframes.h"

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

std::string frameList(const std::vector<int>& frames) {
    std::string out;
    for (size_t i = 0; i < frames.size() && i < 24; ++i) out += (i ? ", " : "") + std::to_string(frames[i]);
    if (frames.size() > 24) out += ", ... (" + std::to_string(frames.size()) + " frames)";
    return out;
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
    // Key marks on the slider: paint keys of the selection (amber triangles, below), every parameter key
    // of the scene (violet ticks, above) and the keys of the parameter offered for keying (cyan triangles,
    // above).
    const std::set<int> keyed = paintKeyFrames(editor, scene);
    const std::vector<int> anyParamKeyed = paramKeyFrames(scene);
    const std::vector<int> paramKeyed =
        paramName.empty() ? std::vector<int>{} : paramKeyFrames(scene, paramTarget, paramName);
    if (ImGui::IsItemHovered() && (!keyed.empty() || !anyParamKeyed.empty())) {
        std::string tip;
        if (!keyed.empty()) tip += "paint keys (selection): " + frameList({keyed.begin(), keyed.end()});
        if (!anyParamKeyed.empty())
            tip += std::string(tip.empty() ? "" : "\n") + "parameter keys: " + frameList(anyParamKeyed);
        if (!paramKeyed.empty()) tip += "\n" + paramName + ": " + frameList(paramKeyed);
        ImGui::SetTooltip("%s", tip.c_str());
    }
    if (!keyed.empty() || !anyParamKeyed.empty()) {
        ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
        ImDrawList* dl = ImGui::GetWindowDrawList();
        float span = static_cast<float>(std::max(tl.lastFrame - tl.firstFrame, 1));
        auto xOf = [&](int f) { return lo.x + (hi.x - lo.x) * static_cast<float>(f - tl.firstFrame) / span; };
        for (int f : keyed) {
            float x = xOf(f);
            dl->AddTriangleFilled(ImVec2(x - 4, hi.y), ImVec2(x + 4, hi.y), ImVec2(x, hi.y - 6),
                                  IM_COL32(255, 200, 60, 255));
        }
        for (int f : anyParamKeyed) {
            float x = xOf(f);
            dl->AddRectFilled(ImVec2(x - 1, lo.y), ImVec2(x + 1, lo.y + 5), IM_COL32(190, 140, 255, 255));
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
    sameLineIfFits(buttonWidth("Auto key") + ImGui::GetFrameHeight());
    ImGui::Checkbox("Auto key", &editor.autoKey);
    ui::noteItem("timeline/autokey");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "On: painting a control map that has keys also keys it at this frame (one undo step).\n"
            "Off: such paint lasts only until the frame changes, unless you key it.");
    sameLineIfFits(buttonWidth("Key paint"));
    if (ImGui::Button("Key paint")) {
        auto err = editor.setPaintKeys(std::nullopt, interp);
        message_ = err ? *err : "";
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Keys the painted control values of the selected objects at this frame\n"
                          "(every control they have painted or keyed).");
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
