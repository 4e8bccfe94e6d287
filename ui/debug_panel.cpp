#include "panels.h"

#include <algorithm>
#include <cstdio>

namespace easel::ui {

std::string formatBytes(size_t bytes) {
    char buf[64];
    if (bytes >= (size_t(1) << 20))
        std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
    else if (bytes >= 1024)
        std::snprintf(buf, sizeof buf, "%.1f KiB", static_cast<double>(bytes) / 1024.0);
    else
        std::snprintf(buf, sizeof buf, "%zu B", bytes);
    return buf;
}

DebugActions drawDebugPanel(const RenderReport& r, DebugState& s) {
    DebugActions a;
    if (ImGui::CollapsingHeader("Debug view", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (ImGui::BeginCombo("Target", s.target.c_str())) {
            for (const auto& t : r.targets) {
                bool sel = t.name == s.target;
                if (ImGui::Selectable(t.name.c_str(), sel)) {
                    s.target = t.name;
                    a.viewChanged = true;
                }
                if (ImGui::IsItemHovered() && !t.description.empty())
                    ImGui::SetTooltip("%s", t.description.c_str());
            }
            ImGui::EndCombo();
        }
        const char* names[4] = {"R", "G", "B", "A"};
        for (int c = 0; c < 4; ++c) {
            if (c) ImGui::SameLine();
            a.viewChanged |= ImGui::Checkbox(names[c], &s.channels[c]);
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("RGB")) {
            s.channels[0] = s.channels[1] = s.channels[2] = true;
            s.channels[3] = false;
            a.viewChanged = true;
        }
        a.viewChanged |= ImGui::Checkbox("Negative (+ blue, - red)", &s.negative);
        a.viewChanged |= ImGui::Checkbox("sRGB encode", &s.srgb);
        ImGui::SameLine();
        a.viewChanged |= ImGui::Checkbox("Lab", &s.lab);
        a.viewChanged |=
            ImGui::SliderFloat("Exposure", &s.exposure, 0.01f, 100.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    }
    if (ImGui::CollapsingHeader("Passes", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (!r.frameMs.empty()) {
            // Whole-frame time of the last frames the editor rendered (CPU wall clock, render + present).
            float worst = 0.0f, sum = 0.0f;
            for (float f : r.frameMs) worst = std::max(worst, f), sum += f;
            const std::string overlay =
                "frame " + std::to_string(static_cast<int>(r.frameMs.back() + 0.5f)) + " ms, mean " +
                std::to_string(static_cast<int>(sum / static_cast<float>(r.frameMs.size()) + 0.5f)) +
                ", max " + std::to_string(static_cast<int>(worst + 0.5f));
            ImGui::PlotLines("##frames", r.frameMs.data(), static_cast<int>(r.frameMs.size()), 0,
                             overlay.c_str(), 0.0f, worst * 1.1f + 1.0f,
                             ImVec2(ImGui::GetContentRegionAvail().x, 48));
        }
        if (ImGui::BeginTable("passes", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
            ImGui::TableSetupColumn("on", ImGuiTableColumnFlags_WidthFixed, 24.0f);
            ImGui::TableSetupColumn("pass");
            // Wide enough for "1234.56 / 1234.56" at any panel width.
            ImGui::TableSetupColumn("GPU / CPU ms", ImGuiTableColumnFlags_WidthFixed,
                                    ImGui::CalcTextSize("0000.00 / 0000.00").x);
            ImGui::TableSetupColumn("last frames", ImGuiTableColumnFlags_WidthFixed, 90.0f);
            ImGui::TableHeadersRow();
            for (const auto& p : r.passes) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                bool on = p.enabled;
                ImGui::PushID(p.name.c_str());
                if (ImGui::Checkbox("##on", &on)) a.passToggles.emplace_back(p.name, on);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(p.label.c_str());
                ImGui::TableNextColumn();
                if (p.skipped && p.enabled) {
                    ImGui::TextDisabled("skipped");
                    if (ImGui::IsItemHovered())
                        ImGui::SetTooltip(
                            "Nothing in the scene paints or drives this pass's control channels, "
                            "so it would change nothing.");
                } else {
                    ImGui::Text("%.2f / %.2f", p.gpuMs, p.cpuMs);
                }
                ImGui::TableNextColumn();
                if (!p.history.empty())
                    ImGui::PlotLines("##plot", p.history.data(), static_cast<int>(p.history.size()), 0,
                                     nullptr, 0.0f, FLT_MAX, ImVec2(86, 18));
                ImGui::PopID();
            }
            ImGui::EndTable();
        }
        if (ImGui::Button("Reload shaders")) a.reloadShaders = true;
        ImGui::SameLine();
        ImGui::TextDisabled("(also automatic on save)");
    }
    if (ImGui::CollapsingHeader("Model only what the scene requires")) {
        std::string live;
        for (const auto& n : r.liveControls) live += (live.empty() ? "" : ", ") + n;
        ImGui::TextWrapped("Live control channels: %zu of 12 (%s); passes skipped: %zu",
                           r.liveControls.size(), live.empty() ? "none painted or driven" : live.c_str(),
                           r.passesSkipped);
        ImGui::TextWrapped("Parameters compiled in: %zu (the values that held still, as constants)",
                           r.parametersBaked);
        ImGui::Text("Targets allocated: %zu in %zu textures (%s; shared textures counted once)",
                    r.targets.size(), r.textureCount, formatBytes(r.textureBytes).c_str());
        for (const auto& t : r.targets)
            ImGui::BulletText("%s %dx%d %s%s %s", t.name.c_str(), t.width, t.height, t.format.c_str(),
                              t.copies > 1 ? " x2 (ping-pong)" : "", formatBytes(t.bytes).c_str());
        ImGui::Text("Shader variants compiled: %zu (%zu compiles)", r.variants.size(), r.shaderCompiles);
        for (const auto& v : r.variants) ImGui::BulletText("%s", v.c_str());
        ImGui::Text("Painted maps: %zu of %zu (%s)", r.paintedMaps, r.meshMaps,
                    formatBytes(r.paintedBytes).c_str());
        ImGui::Text("Uploads: %zu primitives, %zu control ranges, %s", r.primitivesUploaded,
                    r.controlRangeUploads, formatBytes(r.bytesUploaded).c_str());
        ImGui::Text("Uploaded by the last frame: %s", formatBytes(r.frameBytesUploaded).c_str());
        ImGui::Text("Frames rendered: %zu", r.framesRendered);
        ImGui::Text("Redraws: %zu (%zu in the last second; none while nothing changes)", r.redraws,
                    r.redrawsLastSecond);
    }
    return a;
}

void drawShaderErrors(const RenderReport& r) {
    if (r.diagnostics.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextUnformatted("Shader errors (the last good program keeps running):");
    for (const auto& [variant, log] : r.diagnostics) {
        ImGui::TextUnformatted(variant.c_str());
        ImGui::TextWrapped("%s", log.c_str());
    }
    ImGui::PopStyleColor();
}

void drawStatusBar(const StatusInfo& s, float height) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y + vp->WorkSize.y - height));
    ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x, height));
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    ImGui::Text(
        "%dx%d (internal %dx%d, scale %.2f) | frame %.1f ms, GPU %.1f ms | targets %zu, %s | %s%s | %s",
        s.viewportW, s.viewportH, s.internalW, s.internalH, s.renderScale, s.frameMs, s.gpuMs, s.targetCount,
        formatBytes(s.targetBytes).c_str(), s.style.c_str(), s.modified ? " (modified)" : "",
        s.message.c_str());
    // A long message runs past a narrow window: the whole of it on hover.
    if (!s.message.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", s.message.c_str());
    ImGui::End();
}

} // namespace easel::ui
