#include "editor_window.h"

#include "scene/keyframes.h"

#include "edit/rename_command.h"
#include "gizmo_overlay.h"
#include "headless.h"
#include "item_rects.h"
#include "style/material_decl.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace easel::app {
namespace {

// Every number of a transform is finite (a typed value can overflow to inf): only such a one is previewed.
bool finite(const Transform& t) {
    const glm::mat4 trs(glm::vec4(t.translation, 1.0f), glm::vec4(t.scale, 1.0f),
                        glm::vec4(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w), glm::vec4(1.0f));
    for (const glm::mat4& m : {trs, t.matrix})
        for (int c = 0; c < 4; ++c)
            if (glm::any(glm::isnan(m[c])) || glm::any(glm::isinf(m[c]))) return false;
    return true;
}

} // namespace

void EditorApp::drawMenu() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("New", "Ctrl+N")) requestDiscard([this] { newScene(); });
        if (ImGui::MenuItem("Open...", "Ctrl+O")) requestDiscard([this] { showOpenBrowser(); });
        if (ImGui::MenuItem("Open demo scene")) requestDiscard([this] { openDemo(); });
        if (ImGui::MenuItem("Save", "Ctrl+S")) save();
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) saveAs();
        if (ImGui::BeginMenu("Recent", !recent_.files().empty())) {
            for (const auto& f : recent_.files())
                if (ImGui::MenuItem(f.c_str())) requestDiscard([this, f] { openFileInBackground(f); });
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Render image / sequence...", "F12")) openRenderDialog();
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        std::string u = "Undo " + editor_.history().undoLabel(), r = "Redo " + editor_.history().redoLabel();
        if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, editor_.history().canUndo())) editor_.undo();
        if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, editor_.history().canRedo())) editor_.redo();
        ImGui::Separator();
        const bool holding = gizmo_.dragging() || editor_.inStroke(), any = !editor_.selection().empty();
        if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, any && !holding))
            if (auto err = editor_.duplicateNodes(editor_.selection())) setMessage(*err);
        if (ImGui::MenuItem("Delete", "Delete", false, any && !holding))
            if (auto err = editor_.deleteNodes(editor_.selection())) setMessage(*err);
        if (ImGui::MenuItem("Rename", "F2", false, editor_.selection().size() == 1)) renameRequested_ = true;
        ImGui::EndMenu();
    }
    const bool viewMenu = ImGui::BeginMenu("View");
    ui::noteItem("menu/View");
    if (viewMenu) {
        if (ImGui::MenuItem("Frame selection (or scene)", "F")) frameNodes(editor_.selection());
        for (double scale : {0.5, 1.0, 2.0}) {
            std::string label = "Render scale " + std::string(scale == 0.5   ? "0.5"
                                                              : scale == 1.0 ? "1"
                                                                             : "2");
            if (ImGui::MenuItem(label.c_str(), nullptr, std::abs(renderer_.renderScale() - scale) < 1e-6))
                if (auto err = editor_.setParam("renderScale", scale)) setMessage(*err);
        }
        ImGui::TextDisabled("(any value 0.25..2: Style > Framework > Output)");
        drawQualityMenu();
        const bool fromView = ImGui::MenuItem("Camera from view");
        ui::noteItem("menu/Camera from view");
        if (fromView) cameraFromView();
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip(
                "A scene camera (a glTF camera node) where the viewport looks from; F12 renders it");
        if (ImGui::BeginMenu("Look through")) {
            if (ImGui::MenuItem("Editor camera", nullptr, lookThrough_ < 0))
                leaveLookThrough(), sceneDirty_ = true;
            bool any = false;
            for (size_t n = 0; n < scene_.nodes.size(); ++n) {
                if (scene_.nodes[n].camera < 0) continue;
                any = true;
                if (ImGui::MenuItem(scene_.nodes[n].name.c_str(), nullptr,
                                    lookThrough_ == static_cast<int>(n)))
                    setLookThrough(static_cast<int>(n));
            }
            if (!any) ImGui::TextDisabled("(the scene has no cameras)");
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem("Orthographic", nullptr, camera_.orthographic))
            camera_.orthographic = !camera_.orthographic, standardOrtho_ = false, sceneDirty_ = true;
        if (ImGui::BeginMenu("Standard views")) {
            const char* names[3][2] = {{"Front", "Back"}, {"Right", "Left"}, {"Top", "Bottom"}};
            const char* keysOf[3][2] = {
                {"Numpad 1", "Ctrl+Numpad 1"}, {"Numpad 3", "Ctrl+Numpad 3"}, {"Numpad 7", "Ctrl+Numpad 7"}};
            for (int v = 0; v < 3; ++v)
                for (int o = 0; o < 2; ++o)
                    if (ImGui::MenuItem(names[v][o], keysOf[v][o])) setStandardView(v, o == 1);
            ImGui::EndMenu();
        }
        drawBookmarksMenu();
        if (ImGui::BeginMenu("Shading")) {
            for (Shading sh : {Shading::Style, Shading::Framework, Shading::FlatColour, Shading::Controls}) {
                const std::string key = std::to_string(5 + static_cast<int>(sh));
                if (ImGui::MenuItem(shadingName(sh), key.c_str(), shading_ == sh)) setShading(sh);
            }
            ImGui::TextDisabled("(the control overlay shows the brush's channel)");
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem("Middle-drag orbits (Blender)", nullptr, settings_.middleDragOrbits))
            settings_.middleDragOrbits = !settings_.middleDragOrbits;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("On: middle-drag orbits, Shift+middle-drag pans, Ctrl+middle-drag dollies.\n"
                              "Alt+left/middle/right drag (Maya) works either way.");
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        if (ImGui::MenuItem("Keyboard shortcuts", "F1")) showHelp_ = true;
        if (ImGui::MenuItem("Import warnings", nullptr, false, true)) showWarnings_ = true;
        ImGui::EndMenu();
    }
    // The tools, as in Maya's tool box: Select Q, Move W, Rotate E, Scale R (the brush is B).
    ImGui::Separator();
    if (auto tool = ui::drawToolBar(brushPanel_.active() ? GizmoMode::Select : gizmo_.mode)) setTool(*tool);
    ImGui::EndMainMenuBar();
}

void EditorApp::loadQualityLevelsForStyle() {
    if (qualityStyle_ == scene_.stylization.style) return;
    qualityStyle_ = scene_.stylization.style;
    qualityLevels_.reset();
    qualityError_.clear();
    try {
        qualityLevels_ = loadQualityLevels(qualityPresetDir(), qualityStyle_, &qualityFile_);
    } catch (const std::exception& e) {
        qualityError_ = e.what();
    }
}

EditError EditorApp::chooseQuality(const QualityLevel* l) {
    sceneDirty_ = true;
    if (!l) {
        renderer_.setQuality(RenderQuality{});
        qualityLevel_.clear();
        return std::nullopt;
    }
    if (auto err = editor_.setParam("renderScale", static_cast<double>(l->settings.renderScale))) return err;
    renderer_.setQuality(withSceneLights(l->settings, sceneLightCount(scene_)));
    qualityLevel_ = l->name;
    return std::nullopt;
}

void EditorApp::drawQualityMenu() {
    loadQualityLevelsForStyle();
    if (!ImGui::BeginMenu("Quality")) return;
    if (ImGui::MenuItem("Scene settings", nullptr, qualityLevel_.empty())) chooseQuality(nullptr);
    if (!qualityLevels_) {
        ImGui::TextDisabled("%s", qualityError_.empty() ? "(no measured levels for this style)"
                                                        : qualityError_.c_str());
    } else {
        for (const QualityLevel& l : qualityLevels_->levels) {
            char label[160];
            std::snprintf(label, sizeof label, "%s  (%.0f ms, %.1f dB)", l.name.c_str(), l.ms, l.psnrDb);
            if (ImGui::MenuItem(label, nullptr, qualityLevel_ == l.name))
                if (auto err = chooseQuality(&l)) setMessage(*err);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("render scale %g, %s targets, anti-aliasing %s, shadow maps %d, %d lights",
                                  static_cast<double>(l.settings.renderScale),
                                  precisionName(l.settings.precision),
                                  antiAliasingName(l.settings.antiAliasing), l.settings.shadowMapSize,
                                  l.settings.maxLights);
        }
        ImGui::TextDisabled("measured: %s (%s)", qualityLevels_->measuredOn.c_str(),
                            std::filesystem::path(qualityFile_).filename().string().c_str());
    }
    ImGui::EndMenu();
}

std::vector<int> EditorApp::outlinerSelection(const ui::OutlinerActions& a) {
    const int clicked = *a.select;
    const auto& rows = a.rows;
    auto row = [&](int node) { return std::find(rows.begin(), rows.end(), node) - rows.begin(); };
    if (a.range && outlinerAnchor_ >= 0 && static_cast<size_t>(row(outlinerAnchor_)) < rows.size()) {
        // Shift: the rows from the anchor to the clicked one, the clicked one last (the active node).
        auto lo = std::min(row(outlinerAnchor_), row(clicked)),
             hi = std::max(row(outlinerAnchor_), row(clicked));
        std::vector<int> sel(rows.begin() + lo, rows.begin() + hi + 1);
        sel.erase(std::remove(sel.begin(), sel.end(), clicked), sel.end());
        sel.push_back(clicked);
        return sel;
    }
    outlinerAnchor_ = clicked;
    if (!a.toggle) return {clicked};
    std::vector<int> sel = editor_.selection();
    auto it = std::find(sel.begin(), sel.end(), clicked);
    if (it != sel.end())
        sel.erase(it);
    else
        sel.push_back(clicked);
    return sel;
}

void EditorApp::drawLeftPanel(float top, float height) {
    // Side panels follow the window's height and keep the width the artist drags them to.
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, top));
    ImGui::SetNextWindowSize(ImVec2(leftW_, height));
    ImGui::SetNextWindowSizeConstraints(ImVec2(180, height),
                                        ImVec2(std::max(vp->WorkSize.x * 0.35f, 180.0f), height));
    ImGui::Begin("Scene", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
    ui::noteWindow("panel/left");
    if (ImGui::IsWindowHovered() || ImGui::IsWindowFocused()) leftW_ = ImGui::GetWindowWidth();
    if (ImGui::CollapsingHeader("Outliner", ImGuiTreeNodeFlags_DefaultOpen)) {
        ui::OutlinerActions a = ui::drawOutliner(
            scene_, editor_.selection(),
            renameRequested_ && editor_.selection().size() == 1 ? editor_.selection().front() : -1);
        renameRequested_ = false;
        if (a.select) editor_.setSelection(outlinerSelection(a));
        if (a.toggleVisible)
            editor_.setVisible(*a.toggleVisible,
                               !scene_.nodes[static_cast<size_t>(*a.toggleVisible)].visible);
        if (a.rename) {
            const std::string& before = scene_.nodes[static_cast<size_t>(a.rename->first)].name;
            if (!a.rename->second.empty() && a.rename->second != before)
                editor_.history().execute(
                    std::make_unique<RenameNodeCommand>(a.rename->first, before, a.rename->second), scene_,
                    editor_.changes());
        }
        if (a.frame) frameNodes({*a.frame});
    }
    drawCreatePanel();
    if (ImGui::CollapsingHeader("Attributes", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (editor_.selection().size() == 1) {
            int n = editor_.selection().front();
            const Node& node = scene_.nodes[static_cast<size_t>(n)];
            ImGui::Text("%s", node.name.c_str());
            if (auto t = ui::drawTransform(scene_, n)) editTransform(n, t->transform, t->commit);
            if (node.mesh >= 0 && !scene_.meshes[static_cast<size_t>(node.mesh)].primitives.empty()) {
                int mi = scene_.meshes[static_cast<size_t>(node.mesh)].primitives.front().material;
                if (mi >= 0 && static_cast<size_t>(mi) < scene_.materials.size()) {
                    Material& m = scene_.materials[static_cast<size_t>(mi)];
                    sectionTitle(("Material: " + m.name).c_str());
                    // A colour drag previews live and becomes one undo step when it ends.
                    glm::vec4 base = m.baseColorFactor;
                    if (ImGui::ColorEdit4("Base colour", &base.x)) {
                        materialEdit_.preview(m);
                        m.baseColorFactor = base;
                        editor_.changes().markMaterial(mi);
                    }
                    if (ImGui::IsItemDeactivatedAfterEdit() && materialEdit_.active()) {
                        Material edited = m;
                        m = materialEdit_.finish(m);
                        if (auto err = editor_.setMaterial(mi, edited, "Base colour")) setMessage(*err);
                    }
                    materialPanel_.drawEmission(editor_, mi);
                    const ui::ParamKeyMarks materialKeys{
                        keyedParams(scene_, "material:" + std::to_string(mi)),
                        keyFrame(scene_.timeline.time, scene_.timeline.fps)};
                    for (const auto& e :
                         ui::drawParamSet(materialParams(m.kind), m.painterly, "material", &materialKeys)) {
                        editMaterialParam(mi, e);
                    }
                    if (ImGui::TreeNode("NoiseFX")) {
                        materialPanel_.drawNoise(editor_, findStyle(scene_.stylization.style), mi);
                        ImGui::TreePop();
                    }
                    const bool presetsOpen = ImGui::TreeNode("Material presets");
                    ui::noteItem("tree/Material presets");
                    if (presetsOpen) {
                        MaterialPanelHooks hooks{[this](const std::string& p) { return thumbnailTexture(p); },
                                                 [this](const Material& mat, const std::string& p) {
                                                     renderMaterialThumbnail(mat, p);
                                                 }};
                        materialPanel_.drawPresets(editor_, mi, hooks);
                        ImGui::TreePop();
                    }
                }
            }
        } else {
            ImGui::TextDisabled(editor_.selection().empty() ? "Nothing selected" : "Several nodes selected");
        }
    }
    ImGui::End();
}

// A drag writes its live values into the scene for the renderer; its release puts back the value from before
// the drag and edits through the Editor, which records before and after: one undo step.
void EditorApp::editStyleParam(const ui::ParamEdit& e) {
    ParamValues& live = scene_.stylization.params;
    if (!e.commit) {
        styleEdit_.preview(live);
        live[e.name] = e.value;
        editor_.changes().markStylization();
        return;
    }
    live = styleEdit_.finish(live);
    editor_.changes().markStylization(); // a refused value leaves the value from before on screen
    std::string warning;
    if (auto err = editor_.setParam(e.name, e.value, &warning))
        setMessage(*err);
    else if (!warning.empty())
        setMessage(warning);
    lastParam_ = e.name;
    lastParamTarget_ = "style";
}

void EditorApp::editMaterialParam(int material, const ui::ParamEdit& e) {
    Material& live = scene_.materials.at(static_cast<size_t>(material));
    if (!e.commit) {
        materialEdit_.preview(live);
        live.painterly[e.name] = e.value;
        editor_.changes().markMaterial(material);
        return;
    }
    live = materialEdit_.finish(live);
    editor_.changes().markMaterial(material); // a refused value leaves the value from before on screen
    if (auto err = editor_.setMaterialParam(material, e.name, e.value)) setMessage(*err);
    lastParam_ = e.name;
    lastParamTarget_ = "material:" + std::to_string(material);
}

void EditorApp::editTransform(int node, const Transform& t, bool commit) {
    Transform& live = scene_.nodes.at(static_cast<size_t>(node)).transform;
    sceneDirty_ = true;
    if (!commit) {
        if (!finite(t)) return; // a typed 1e39 (inf) is never shown; the release refuses it with a message
        transformEdit_.preview(live);
        live = t;
        return;
    }
    live = transformEdit_.finish(live);
    if (auto err = editor_.setTransform(node, t)) setMessage(*err);
}

void EditorApp::drawCreatePanel() {
    if (!ImGui::CollapsingHeader("Proxies")) return;
    for (const char* shape : {"sphere", "box", "plane"}) {
        std::string label = std::string("Proxy ") + shape;
        if (ImGui::Button(label.c_str())) createProxy(shape);
        ImGui::SameLine();
    }
    if (ImGui::Button("Lens")) createLensProxy();
    if (ImGui::Checkbox("Show proxies (editor only)", &showProxies_)) presentDirty_ = true;
    if (editor_.selection().size() == 1) {
        const Node& node = scene_.nodes[static_cast<size_t>(editor_.selection().front())];
        if (node.mesh >= 0 && !scene_.meshes[static_cast<size_t>(node.mesh)].primitives.empty()) {
            int mi = scene_.meshes[static_cast<size_t>(node.mesh)].primitives.front().material;
            if (mi >= 0 && static_cast<size_t>(mi) < scene_.materials.size()) {
                Material m = scene_.materials[static_cast<size_t>(mi)];
                bool proxy = m.kind == MaterialKind::Proxy;
                if (ImGui::Checkbox("Selection's material is a proxy", &proxy)) {
                    m.kind = proxy ? MaterialKind::Proxy : MaterialKind::Painterly;
                    m.painterly.clear(); // the attribute sets differ between kinds
                    editor_.setMaterial(mi, m, proxy ? "Make proxy" : "Make painterly");
                }
            }
        }
    }
}

void EditorApp::drawRightPanel(float top, float height) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x - rightW_, top));
    ImGui::SetNextWindowSize(ImVec2(rightW_, height));
    ImGui::SetNextWindowSizeConstraints(ImVec2(240, height),
                                        ImVec2(std::max(vp->WorkSize.x * 0.45f, 240.0f), height));
    ImGui::Begin("Style", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
    if (ImGui::IsWindowHovered() || ImGui::IsWindowFocused()) rightW_ = ImGui::GetWindowWidth();
    if (ImGui::BeginTabBar("tabs")) {
        const bool tabStyle = ImGui::BeginTabItem("Style");
        ui::noteItem("tab/Style");
        if (tabStyle) {
            const StyleDecl* style = findStyle(scene_.stylization.style);
            if (ImGui::BeginCombo("Style", style ? style->label.c_str() : "?")) {
                for (const auto& s : styleDecls())
                    if (ImGui::Selectable(s.label.c_str(), style && s.name == style->name))
                        editor_.setStyle(s.name);
                ImGui::EndCombo();
            }
            const ui::ParamKeyMarks styleKeys{keyedParams(scene_, "style"),
                                              keyFrame(scene_.timeline.time, scene_.timeline.fps)};
            auto edit = [&](const ParamSet& set, const char* id) {
                for (const auto& e : ui::drawParamSet(set, scene_.stylization.params, id, &styleKeys))
                    editStyleParam(e);
            };
            if (style && !style->params.decls().empty()) {
                sectionTitle(style->label.c_str());
                edit(style->params, "style");
            }
            sectionTitle("Framework");
            edit(frameworkDecl().params, "framework");
            if (style) ui::drawSceneControls(*style, scene_.stylization.controls);
            ImGui::EndTabItem();
        }
        const bool tabPresets = ImGui::BeginTabItem("Presets");
        ui::noteItem("tab/Presets");
        if (tabPresets) {
            PresetBrowserHooks hooks{
                [this](const std::string& p) { return thumbnailTexture(p); },
                [this](const StylePreset& pr, const std::string& p) { renderThumbnail(pr, p); }};
            presets_.draw(editor_, hooks);
            ImGui::EndTabItem();
        }
        const bool tabPaint = ImGui::BeginTabItem("Paint");
        ui::noteItem("tab/Paint");
        if (tabPaint) {
            brushPanel_.draw(editor_, findStyle(scene_.stylization.style));
            ImGui::EndTabItem();
        }
        const bool tabDebug = ImGui::BeginTabItem("Debug");
        ui::noteItem("tab/Debug");
        if (tabDebug) {
            ui::DebugActions a = ui::drawDebugPanel(report(), debug_);
            for (const auto& [name, on] : a.passToggles)
                renderer_.graph().setEnabled(name, on), sceneDirty_ = true;
            if (a.reloadShaders) shaders_.reloadAll(), sceneDirty_ = true;
            if (a.viewChanged) presentDirty_ = true;
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    ImGui::End();
}

void EditorApp::drawViewport(float left, float top, float width, float height) {
    ImGui::SetNextWindowPos(ImVec2(left, top));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    // No border: it would be drawn over the render's outermost pixels (the viewport shows the final render
    // edge to edge, tests/ui/test_viewport_render.cpp).
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::Begin("Viewport", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse);
    ImVec2 avail = ImGui::GetContentRegionAvail();
    float sx = 1.0f, sy = 1.0f;
    glfwGetWindowContentScale(window_.window(), &sx, &sy);
    int w = std::max(0, static_cast<int>(avail.x * sx)), h = std::max(0, static_cast<int>(avail.y * sy));
    if (w != viewportW_ || h != viewportH_) sceneDirty_ = true;
    viewportW_ = w;
    viewportH_ = h;
    viewportOrigin_ = ImGui::GetCursorScreenPos();
    viewportSize_ = avail;
    if (w > 0 && h > 0 && presented_) {
        // The presented texture has row 0 at the bottom: flip V.
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(presented_)), avail, ImVec2(0, 1),
                     ImVec2(1, 0));
        handleViewportInput(viewportOrigin_, avail);
    }
    if (brushPanel_.active() && brushPanel_.overlay() && w > 0 && h > 0) {
        // The overlay's legend: which channel is shown and what its colours mean.
        ImDrawList* dl = ImGui::GetWindowDrawList();
        const std::string text = "Painting " + std::string(controlChannelName(editor_.brush.channel));
        const ImVec2 p(viewportOrigin_.x + 10, viewportOrigin_.y + avail.y - 30);
        const float tw = ImGui::CalcTextSize(text.c_str()).x;
        dl->AddRectFilled(ImVec2(p.x - 6, p.y - 4),
                          ImVec2(p.x + tw + 14 + 98 + ImGui::CalcTextSize("+1 (outlined)").x + 8, p.y + 22),
                          IM_COL32(20, 20, 20, 200), 4);
        dl->AddText(p, IM_COL32(240, 240, 240, 255), text.c_str());
        const float x0 = p.x + tw + 14;
        dl->AddRectFilled(ImVec2(x0, p.y + 2), ImVec2(x0 + 14, p.y + 16), IM_COL32(255, 31, 13, 255));
        dl->AddText(ImVec2(x0 + 18, p.y), IM_COL32(240, 240, 240, 255), "-1");
        dl->AddRectFilled(ImVec2(x0 + 44, p.y + 2), ImVec2(x0 + 58, p.y + 16), IM_COL32(128, 128, 128, 255));
        dl->AddText(ImVec2(x0 + 62, p.y), IM_COL32(240, 240, 240, 255), "0");
        dl->AddRectFilled(ImVec2(x0 + 80, p.y + 2), ImVec2(x0 + 94, p.y + 16), IM_COL32(13, 89, 255, 255));
        dl->AddText(ImVec2(x0 + 98, p.y), IM_COL32(240, 240, 240, 255), "+1 (outlined)");
    }
    if (w > 0 && h > 0 && !brushPanel_.active()) {
        const ViewCamera cam = viewCamera(static_cast<int>(avail.x), static_cast<int>(avail.y));
        if (auto g = gizmo_.geometry(scene_, gizmo_.targetNodes(editor_), cam))
            ui::drawGizmo(ImGui::GetWindowDrawList(), viewportOrigin_, avail, cam, gizmo_.mode, *g,
                          gizmoHover_);
    }
    {
        // What the viewport shows when it is not the plain picture: the shading mode, and paint that the next
        // frame change will lose (top right, over the picture; never in the rendered image).
        std::vector<std::pair<std::string, ImU32>> lines;
        if (shading_ != Shading::Style)
            lines.emplace_back(std::string("Shading: ") + shadingName(shading_) + " (5 shows the style)",
                               IM_COL32(240, 240, 240, 255));
        if (!editor_.unkeyedPaint().empty())
            lines.emplace_back(
                "Unkeyed paint: changing the frame loses it (Key paint keeps it, or turn on Auto key)",
                IM_COL32(255, 110, 90, 255));
        float y = viewportOrigin_.y + 8;
        ImDrawList* dl = ImGui::GetWindowDrawList();
        for (const auto& [text, colour] : lines) {
            const ImVec2 size = ImGui::CalcTextSize(text.c_str());
            const ImVec2 p(viewportOrigin_.x + avail.x - size.x - 14, y);
            dl->AddRectFilled(ImVec2(p.x - 6, p.y - 3), ImVec2(p.x + size.x + 6, p.y + size.y + 3),
                              IM_COL32(20, 20, 20, 210), 4);
            dl->AddText(p, colour, text.c_str());
            y += size.y + 10;
        }
    }
    ImGui::SetCursorPos(ImVec2(8, 8));
    ui::drawShaderErrors(report());
    ImGui::End();
    ImGui::PopStyleVar(2);
}

void EditorApp::drawModals() {
    drawJobs();
    drawRenderDialog();
    ui::drawHelpWindow(showHelp_, std::string(EASEL_SOURCE_DIR) + "/docs");
    ui::drawWarningsWindow(showWarnings_, path_, scene_.warnings);
    if (auto chosen = browser_.draw()) {
        settings_.lastFolder = std::filesystem::path(*chosen).parent_path().string();
        if (browserIntent_ == BrowserIntent::Open) {
            openFileInBackground(*chosen);
        } else if (browserIntent_ == BrowserIntent::SaveAs) {
            std::error_code ec;
            if (std::filesystem::exists(*chosen, ec)) {
                overwritePath_ = *chosen;
                askOverwrite_ = true;
            } else {
                saveTo(*chosen);
            }
        }
        browserIntent_ = BrowserIntent::None;
    }
    if (!browser_.isOpen() && browserIntent_ == BrowserIntent::None && !askOverwrite_ &&
        !ImGui::IsPopupOpen("Overwrite?") && pendingAfterSave_) {
        // Save As on behalf of the unsaved-changes prompt ended: go on only if the scene was saved.
        auto then = std::move(pendingAfterSave_);
        pendingAfterSave_ = nullptr;
        if (!modified()) then();
    }
    if (askOverwrite_) {
        ImGui::OpenPopup("Overwrite?");
        askOverwrite_ = false;
    }
    if (ImGui::BeginPopupModal("Overwrite?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s already exists. Replace it?", overwritePath_.c_str());
        if (ImGui::Button("Replace")) saveTo(overwritePath_), ImGui::CloseCurrentPopup();
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (askStopRender_) {
        ImGui::OpenPopup("Render running");
        askStopRender_ = false;
    }
    if (ImGui::BeginPopupModal("Render running", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted("File > Render is still writing frames. Stop it and quit?");
        ImGui::TextDisabled("The frame being written completes; the frames already written stay.");
        if (ImGui::Button("Stop and quit")) {
            ImGui::CloseCurrentPopup();
            if (renderJob_) renderJob_->cancel(), renderJob_->finish();
            requestQuit(); // on to the unsaved-changes question, if any
        }
        ImGui::SameLine();
        if (ImGui::Button("Keep rendering") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (askDiscard_) {
        ImGui::OpenPopup("Unsaved changes");
        askDiscard_ = false;
    }
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const std::string name =
            path_.empty() ? "The scene" : std::filesystem::path(path_).filename().string();
        ImGui::Text("%s has unsaved changes. Save them first?", name.c_str());
        if (ImGui::Button("Save")) {
            auto then = std::move(pendingDiscard_);
            pendingDiscard_ = nullptr;
            ImGui::CloseCurrentPopup();
            if (savesInPlace()) {
                saveTo(path_);
                if (!modified() && then) then(); // a failed save keeps the scene open, with its message
            } else {
                pendingAfterSave_ = std::move(then);
                saveAs();
            }
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard")) {
            if (pendingDiscard_) pendingDiscard_();
            pendingDiscard_ = nullptr;
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
            pendingDiscard_ = nullptr, ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (recovery_.offer()) ImGui::OpenPopup("Recover");
    if (ImGui::BeginPopupModal("Recover", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted("Easel did not exit cleanly last time. Open the recovered scene?");
        const std::string source = recovery_.crashedScenePath();
        ImGui::TextDisabled("%s (unsaved changes to %s)", recovery_.path().c_str(),
                            source.empty() ? "an untitled scene" : source.c_str());
        const bool recoverIt = ImGui::Button("Recover");
        ui::noteItem("recover/recover");
        if (recoverIt) {
            recover();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard")) recovery_.offered(), recovery_.discard(), ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

} // namespace easel::app
