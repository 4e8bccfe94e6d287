#include "brush_panel.h"

#include <cmath>

namespace easel {
namespace {
// The brush controls' tooltips, in the artist's words.
void tip(const char* text) {
    if (!ImGui::IsItemHovered()) return;
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 26.0f);
    ImGui::SetTooltip("%s", text);
    ImGui::PopTextWrapPos();
}
} // namespace

void BrushPanel::scaleRadius(Editor& editor, float factor) {
    BrushSettings b = editor.brush;
    b.radius *= factor;
    editor.setBrush(b);
}

void BrushPanel::draw(Editor& editor, const StyleDecl* style) {
    ImGui::Checkbox("Brush active (B)", &active_);
    tip("Paint control values onto the objects with the left mouse button (B toggles).");
    ImGui::SameLine();
    ImGui::Checkbox("Overlay channel", &overlay_);
    tip("Shows the painted values of the brush channel over the picture: red below 0, blue above.");
    BrushSettings b = editor.brush;
    bool changed = false;
    std::string current(controlChannelName(b.channel));
    if (style) current = effectLabel(*style, b.channel) + "  [" + current + "]";
    if (ImGui::BeginCombo("Channel", current.c_str())) {
        for (int i = 0; i < kControlChannelCount; ++i) {
            ControlChannel c = ControlChannel::fromIndex(i);
            std::string label(controlChannelName(c));
            if (style) {
                std::string effect = effectLabel(*style, c);
                if (effect != label) label = effect + "  [" + label + "]";
            }
            if (ImGui::Selectable(label.c_str(), c == b.channel)) b.channel = c, changed = true;
        }
        ImGui::EndCombo();
    }
    tip("Which effect the brush paints, in the active style's words (the control channel in brackets).");
    const char* modes[] = {"add", "subtract", "set", "smooth", "erase"};
    int mode = static_cast<int>(b.mode);
    if (ImGui::Combo("Mode", &mode, modes, 5)) b.mode = static_cast<BrushMode>(mode), changed = true;
    tip("Add raises the effect, subtract lowers it, set paints the value exactly, smooth evens out what is "
        "there, erase returns it to 0.");
    const char* falloffs[] = {"smooth", "linear", "constant"};
    int falloff = static_cast<int>(b.falloff);
    if (ImGui::Combo("Falloff", &falloff, falloffs, 3))
        b.falloff = static_cast<Falloff>(falloff), changed = true;
    tip("How the brush fades toward its rim: smooth, linear, or constant (a hard edge).");
    bool pixels = b.unit == RadiusUnit::Pixels;
    changed |=
        ImGui::SliderFloat(pixels ? "Radius (px)" : "Radius (world)", &b.radius, pixels ? 1.0f : 0.001f,
                           pixels ? 400.0f : 10.0f, "%.3g", ImGuiSliderFlags_Logarithmic);
    tip("The brush size ([ and ] change it).");
    if (ImGui::Checkbox("Radius in screen pixels", &pixels))
        b.unit = pixels ? RadiusUnit::Pixels : RadiusUnit::World, changed = true;
    tip("On: the brush keeps its size on screen as you zoom. Off: it has a fixed size on the object.");
    changed |= ImGui::SliderFloat("Strength", &b.strength, 0.0f, 1.0f);
    tip("How much each dab adds: low values build the effect up gently over several strokes.");
    changed |= ImGui::SliderFloat("Value", &b.value, -1.0f, 1.0f);
    tip("The value painted: positive strengthens the effect, negative gives its opposite (dilute, dry, "
        "gaps).");
    ImGui::TextUnformatted("Mirror");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("X", &b.mirror[0]);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("Y", &b.mirror[1]);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("Z", &b.mirror[2]);
    changed |= ImGui::Checkbox("Front faces only", &b.frontFacesOnly);
    tip("Paints only surfaces facing you, not the back of the object under the brush.");
    if (changed)
        if (auto err = editor.setBrush(b)) message_ = *err;
    ImGui::Separator();
    ImGui::TextDisabled("Selection (%zu nodes)", editor.selection().size());
    ImGui::SliderFloat("Flood value", &floodValue_, -1.0f, 1.0f);
    tip("The value Flood adds over the whole selection.");
    if (ImGui::Button("Flood")) {
        if (auto err = editor.flood(editor.brush.channel, floodValue_)) message_ = *err;
    }
    tip("Adds half the flood value to every vertex of the selected objects.");
    ImGui::SameLine();
    if (ImGui::Button("Reset")) {
        if (auto err = editor.reset(editor.brush.channel)) message_ = *err;
    }
    tip("Sets the channel back to 0 on the selected objects.");
    ImGui::SameLine();
    if (ImGui::Button("Key painted values")) {
        if (auto err = editor.setPaintKeys(editor.brush.channel.map)) message_ = *err;
    }
    tip("Keys the painted values of this map at the current frame, to animate them over time.");
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
}

void BrushPanel::drawCursor(Editor& editor, const ViewCamera& camera, glm::vec2 uv, ImVec2 origin,
                            ImVec2 size) {
    auto hit = editor.pick(camera.rayThrough(uv));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (!hit) {
        float r = editor.brush.unit == RadiusUnit::Pixels ? editor.brush.radius : 10.0f;
        dl->AddCircle(ImVec2(origin.x + uv.x * size.x, origin.y + uv.y * size.y), r,
                      IM_COL32(255, 255, 255, 90), 48);
        return;
    }
    float radius = editor.worldRadius(camera, hit->point);
    glm::vec3 n = glm::length(hit->normal) > 0.0f ? glm::normalize(hit->normal) : -camera.forward();
    glm::vec3 t = glm::normalize(glm::abs(n.y) < 0.9f ? glm::cross(n, glm::vec3(0, 1, 0))
                                                      : glm::cross(n, glm::vec3(1, 0, 0)));
    glm::vec3 bt = glm::cross(n, t);
    ImVec2 pts[48];
    int count = 0;
    for (int i = 0; i < 48; ++i) {
        float a = static_cast<float>(i) / 48.0f * 6.2831853f;
        glm::vec3 p = hit->point + (t * std::cos(a) + bt * std::sin(a)) * radius + n * radius * 0.02f;
        auto s = camera.project(p);
        if (!s) continue;
        pts[count++] = ImVec2(origin.x + s->x * size.x, origin.y + s->y * size.y);
    }
    dl->AddPolyline(pts, count, IM_COL32(255, 255, 255, 200), ImDrawFlags_Closed, 1.5f);
}

} // namespace easel
