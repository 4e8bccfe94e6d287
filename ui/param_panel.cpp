#include "panels.h"

#include "style/material_decl.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

namespace easel::ui {
namespace {

std::string labelWithUnit(const ParamDecl& d) {
    return d.unit.empty() ? d.label : d.label + " (" + d.unit + ")";
}

void finishItem(std::vector<ParamEdit>& edits, const ParamDecl& d, const ParamValue& v, bool changed,
                const std::string& keyNote) {
    bool commit = ImGui::IsItemDeactivatedAfterEdit();
    if (changed || commit) edits.push_back({d.name, v, commit});
    if (ImGui::IsItemHovered()) {
        // What it does in the artist's words (from the declaration), then the technical facts.
        const std::string what = d.description.empty() ? std::string() : d.description + "\n\n";
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
        if (d.type == ParamType::Float || d.type == ParamType::Int)
            ImGui::SetTooltip("%s%s  range %g..%g (slider %g..%g)%s\nCtrl+click to type a value%s",
                              what.c_str(), d.name.c_str(), d.hardMin, d.hardMax, d.softMin, d.softMax,
                              d.scalesWithRenderScale ? "\nscales with the render scale" : "",
                              keyNote.c_str());
        else
            ImGui::SetTooltip("%s%s%s", what.c_str(), d.name.c_str(), keyNote.c_str());
        ImGui::PopTextWrapPos();
    }
}

// "\nkeyed at frames 1, 6 (a key on this frame)" for a keyed parameter, else empty.
std::string keyNote(const ParamKeyMarks* keys, const std::string& name, bool& onKey) {
    onKey = false;
    if (!keys) return {};
    auto it = keys->frames.find(name);
    if (it == keys->frames.end()) return {};
    std::string list;
    for (size_t i = 0; i < it->second.size() && i < 16; ++i)
        list += (i ? ", " : "") + std::to_string(it->second[i]);
    if (it->second.size() > 16) list += ", ...";
    onKey = std::binary_search(it->second.begin(), it->second.end(), keys->current);
    return "\nkeyed at frame" + std::string(it->second.size() == 1 ? " " : "s ") + list +
           (onKey ? " (a key on this frame)" : " (between keys: the value is interpolated)");
}

// The key mark left of the last widget: a diamond, filled on a key's frame.
void drawKeyMark(bool onKey) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const ImVec2 c(lo.x - 4.5f, (lo.y + hi.y) * 0.5f);
    const float r = 3.5f;
    const ImU32 colour = IM_COL32(80, 220, 255, 255);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 a(c.x, c.y - r), b(c.x + r, c.y), d(c.x, c.y + r), e(c.x - r, c.y);
    if (onKey)
        dl->AddQuadFilled(a, b, d, e, colour);
    else
        dl->AddQuad(a, b, d, e, colour, 1.2f);
}

} // namespace

std::vector<ParamEdit> drawParamSet(const ParamSet& set, const ParamValues& values, const char* id,
                                    const ParamKeyMarks* keys) {
    std::vector<ParamEdit> edits;
    ImGui::PushID(id);
    // Widgets leave room for the widest label of the set, so that no label is cut off at any panel width.
    float labelW = 0.0f;
    for (const ParamDecl& d : set.decls())
        labelW = std::max(labelW, ImGui::CalcTextSize(labelWithUnit(d).c_str()).x);
    ImGui::PushItemWidth(-std::min(labelW + ImGui::GetStyle().ItemInnerSpacing.x * 2.0f,
                                   ImGui::GetContentRegionAvail().x * 0.6f));
    std::string group = "\x01";
    bool open = true;
    for (const ParamDecl& d : set.decls()) {
        if (d.group != group) {
            group = d.group;
            open = group.empty() || ImGui::TreeNodeEx(group.c_str(), ImGuiTreeNodeFlags_DefaultOpen |
                                                                         ImGuiTreeNodeFlags_NoTreePushOnOpen);
        }
        if (!open) continue;
        std::string label = labelWithUnit(d) + "##" + d.name;
        bool onKey = false;
        const std::string note = keyNote(keys, d.name, onKey);
        switch (d.type) {
        case ParamType::Float: {
            auto v = static_cast<float>(paramNumber(values, d));
            bool log = d.softMin > 0.0 && d.softMax / std::max(d.softMin, 1e-30) > 100.0;
            bool changed = ImGui::SliderFloat(label.c_str(), &v, static_cast<float>(d.softMin),
                                              static_cast<float>(d.softMax), "%.4g",
                                              log ? ImGuiSliderFlags_Logarithmic : 0);
            finishItem(edits, d, static_cast<double>(v), changed, note);
            break;
        }
        case ParamType::Int: {
            int v = static_cast<int>(std::lround(paramNumber(values, d)));
            bool changed =
                ImGui::SliderInt(label.c_str(), &v, static_cast<int>(d.softMin), static_cast<int>(d.softMax));
            finishItem(edits, d, static_cast<double>(v), changed, note);
            break;
        }
        case ParamType::Bool: {
            bool v = paramBool(values, d);
            bool changed = ImGui::Checkbox(label.c_str(), &v);
            // A checkbox edit is complete at once.
            if (changed) edits.push_back({d.name, v, true});
            break;
        }
        case ParamType::Color: {
            glm::vec3 c = paramColor(values, d);
            bool changed = ImGui::ColorEdit3(label.c_str(), &c.x);
            finishItem(edits, d, c, changed, note);
            break;
        }
        case ParamType::Enum: {
            std::string cur = paramEnum(values, d);
            if (ImGui::BeginCombo(label.c_str(), cur.c_str())) {
                for (const auto& o : d.options)
                    if (ImGui::Selectable(o.c_str(), o == cur)) edits.push_back({d.name, o, true});
                ImGui::EndCombo();
            }
            break;
        }
        case ParamType::String: {
            std::string cur = paramString(values, d);
            char buf[512];
            std::strncpy(buf, cur.c_str(), sizeof buf - 1);
            buf[sizeof buf - 1] = '\0';
            if (ImGui::InputText(label.c_str(), buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue))
                edits.push_back({d.name, std::string(buf), true});
            break;
        }
        }
        if (!note.empty()) {
            drawKeyMark(onKey);
            if (d.type == ParamType::Bool || d.type == ParamType::Enum || d.type == ParamType::String)
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s%s", d.name.c_str(), note.c_str());
        }
    }
    ImGui::PopItemWidth();
    ImGui::PopID();
    return edits;
}

void drawSceneControls(const StyleDecl& style, const Stylization::Controls& controls) {
    if (!ImGui::TreeNodeEx("Control channels", ImGuiTreeNodeFlags_NoTreePushOnOpen)) return;
    for (int i = 0; i < kControlChannelCount; ++i) {
        const ControlChannel ch = ControlChannel::fromIndex(i);
        const std::string channel(controlChannelName(ch));
        const auto k = static_cast<size_t>(i);
        if (!effectUsed(style, ch)) {
            ImGui::TextDisabled("%s: not used by this style", channel.c_str());
            continue;
        }
        std::string line = effectLabel(style, ch) + " [" + channel + "]";
        char buf[160];
        if (controls.offset[k] != 0.0f) {
            std::snprintf(buf, sizeof buf, "  offset %+.2f", static_cast<double>(controls.offset[k]));
            line += buf;
        }
        const NoiseFx& n = controls.noise[k];
        if (n.enabled) {
            std::snprintf(buf, sizeof buf, "  noise %s x%.2g, %.2g %+.2f", noiseSpaceName(n.space),
                          static_cast<double>(n.scale), static_cast<double>(n.intensity),
                          static_cast<double>(n.shift));
            line += buf;
        }
        ImGui::TextUnformatted(line.c_str());
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "Scene-wide offsets and NoiseFX from the style preset, added to every painterly object");
}

} // namespace easel::ui
