#include "editor_window.h"

#include "edit/rename_command.h"
#include "style/material_decl.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace easel::app {

void EditorApp::drawMenu() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...", "Ctrl+O")) requestDiscard([this] { showOpenBrowser(); });
        if (ImGui::MenuItem("Open demo scene")) requestDiscard([this] { openDemo(); });
        if (ImGui::MenuItem("Save", "Ctrl+S")) save();
        if (ImGui::MenuItem("Save As...")) saveAs();
        if (ImGui::BeginMenu("Recent", !recent_.files().empty())) {
            for (const auto& f : recent_.files())
                if (ImGui::MenuItem(f.c_str())) requestDiscard([this, f] { openFile(f); });
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Quit")) requestDiscard([this] { quit_ = true; });
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        std::string u = "Undo " + editor_.history().undoLabel(), r = "Redo " + editor_.history().redoLabel();
        if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, editor_.history().canUndo())) editor_.undo();
        if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, editor_.history().canRedo())) editor_.redo();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        if (ImGui::MenuItem("Frame scene", "F")) camera_ = framedCamera(scene_), sceneDirty_ = true;
        for (double scale : {0.5, 1.0, 2.0}) {
            std::string label = "Render scale " + std::string(scale == 0.5   ? "0.5"
                                                              : scale == 1.0 ? "1"
                                                                             : "2");
            if (ImGui::MenuItem(label.c_str(), nullptr, std::abs(renderer_.renderScale() - scale) < 1e-6))
                if (auto err = editor_.setParam("renderScale", scale)) setMessage(*err);
        }
        ImGui::TextDisabled("(any value 0.25..2: Style > Framework > Output)");
        if (ImGui::MenuItem("Orthographic", nullptr, camera_.orthographic))
            camera_.orthographic = !camera_.orthographic, sceneDirty_ = true;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void EditorApp::drawLeftPanel(float top, float height) {
    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(300, height));
    ImGui::Begin("Scene", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    if (ImGui::CollapsingHeader("Outliner", ImGuiTreeNodeFlags_DefaultOpen)) {
        ui::OutlinerActions a = ui::drawOutliner(scene_, editor_.selection());
        if (a.select) {
            std::vector<int> sel = a.additive ? editor_.selection() : std::vector<int>{};
            auto it = std::find(sel.begin(), sel.end(), *a.select);
            if (it != sel.end())
                sel.erase(it);
            else
                sel.push_back(*a.select);
            editor_.setSelection(sel);
        }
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
        if (a.frame) {
            // Frame one node: its world bounds.
            auto world = scene_.worldMatrices();
            const Node& n = scene_.nodes[static_cast<size_t>(*a.frame)];
            if (n.mesh >= 0) {
                glm::vec3 lo(1e30f), hi(-1e30f);
                for (const auto& p : scene_.meshes[static_cast<size_t>(n.mesh)].primitives)
                    for (auto v : p.mesh.vertices()) {
                        auto q = p.mesh.point(v);
                        glm::vec3 w(world[static_cast<size_t>(*a.frame)] * glm::vec4(q[0], q[1], q[2], 1));
                        lo = glm::min(lo, w), hi = glm::max(hi, w);
                    }
                if (lo.x <= hi.x) camera_.frame(lo, hi), sceneDirty_ = true;
            }
        }
    }
    drawCreatePanel();
    if (ImGui::CollapsingHeader("Attributes", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (editor_.selection().size() == 1) {
            int n = editor_.selection().front();
            const Node& node = scene_.nodes[static_cast<size_t>(n)];
            ImGui::Text("%s", node.name.c_str());
            if (auto t = ui::drawTransform(scene_, n)) {
                scene_.nodes[static_cast<size_t>(n)].transform = t->transform; // live preview
                sceneDirty_ = true;
                if (t->commit) {
                    scene_.nodes[static_cast<size_t>(n)].transform =
                        transformBeforeEdit_.value_or(t->transform);
                    editor_.setTransform(n, t->transform);
                    transformBeforeEdit_.reset();
                } else if (!transformBeforeEdit_) {
                    transformBeforeEdit_ = node.transform;
                }
            }
            if (node.mesh >= 0 && !scene_.meshes[static_cast<size_t>(node.mesh)].primitives.empty()) {
                int mi = scene_.meshes[static_cast<size_t>(node.mesh)].primitives.front().material;
                if (mi >= 0 && static_cast<size_t>(mi) < scene_.materials.size()) {
                    Material& m = scene_.materials[static_cast<size_t>(mi)];
                    sectionTitle(("Material: " + m.name).c_str());
                    glm::vec4 base = m.baseColorFactor;
                    if (ImGui::ColorEdit4("Base colour", &base.x)) {
                        Material copy = m;
                        copy.baseColorFactor = base;
                        editor_.setMaterial(mi, copy, "Base colour");
                    }
                    for (const auto& e : ui::drawParamSet(materialParams(m.kind), m.painterly, "material")) {
                        if (e.commit) {
                            editor_.setMaterialParam(mi, e.name, e.value);
                            lastParam_ = e.name;
                            lastParamTarget_ = "material:" + std::to_string(mi);
                        } else {
                            m.painterly[e.name] = e.value, editor_.changes().markMaterial(mi);
                        }
                    }
                    if (ImGui::TreeNode("NoiseFX")) {
                        materialPanel_.drawNoise(editor_, findStyle(scene_.stylization.style), mi);
                        ImGui::TreePop();
                    }
                    if (ImGui::TreeNode("Material presets")) {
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
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x - 360, top));
    ImGui::SetNextWindowSize(ImVec2(360, height));
    ImGui::Begin("Style", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    if (ImGui::BeginTabBar("tabs")) {
        if (ImGui::BeginTabItem("Style")) {
            const StyleDecl* style = findStyle(scene_.stylization.style);
            if (ImGui::BeginCombo("Style", style ? style->label.c_str() : "?")) {
                for (const auto& s : styleDecls())
                    if (ImGui::Selectable(s.label.c_str(), style && s.name == style->name))
                        editor_.setStyle(s.name);
                ImGui::EndCombo();
            }
            auto edit = [&](const ParamSet& set, const char* id) {
                for (const auto& e : ui::drawParamSet(set, scene_.stylization.params, id)) {
                    if (dragName_ != e.name) {
                        auto it = scene_.stylization.params.find(e.name);
                        dragStart_ =
                            it == scene_.stylization.params.end() ? std::nullopt : std::optional(it->second);
                        dragName_ = e.name;
                    }
                    if (e.commit) {
                        // Put back the value from before the drag so that the history records before/after.
                        if (dragStart_)
                            scene_.stylization.params[e.name] = *dragStart_;
                        else
                            scene_.stylization.params.erase(e.name);
                        std::string warning;
                        if (auto err = editor_.setParam(e.name, e.value, &warning))
                            setMessage(*err);
                        else if (!warning.empty())
                            setMessage(warning);
                        lastParam_ = e.name;
                        lastParamTarget_ = "style";
                        dragName_.clear();
                        dragStart_.reset();
                    } else {
                        scene_.stylization.params[e.name] = e.value; // live preview while dragging
                        editor_.changes().markStylization();
                    }
                }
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
        if (ImGui::BeginTabItem("Presets")) {
            PresetBrowserHooks hooks{
                [this](const std::string& p) { return thumbnailTexture(p); },
                [this](const StylePreset& pr, const std::string& p) { renderThumbnail(pr, p); }};
            presets_.draw(editor_, hooks);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Paint")) {
            brushPanel_.draw(editor_, findStyle(scene_.stylization.style));
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Debug")) {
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
    if (w > 0 && h > 0 && presented_) {
        // The presented texture has row 0 at the bottom: flip V.
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(presented_)), avail, ImVec2(0, 1),
                     ImVec2(1, 0));
        handleViewportInput(viewportOrigin_, avail);
    }
    ImGui::SetCursorPos(ImVec2(8, 8));
    ui::drawShaderErrors(report());
    ImGui::End();
    ImGui::PopStyleVar();
}

void EditorApp::drawModals() {
    if (auto chosen = browser_.draw()) {
        if (browserIntent_ == BrowserIntent::Open)
            openFile(*chosen);
        else if (browserIntent_ == BrowserIntent::SaveAs)
            saveTo(*chosen);
        browserIntent_ = BrowserIntent::None;
    }
    if (askDiscard_) {
        ImGui::OpenPopup("Unsaved changes");
        askDiscard_ = false;
    }
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted("The scene has unsaved changes. Discard them?");
        if (ImGui::Button("Discard")) {
            if (pendingDiscard_) pendingDiscard_();
            pendingDiscard_ = nullptr;
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) pendingDiscard_ = nullptr, ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    if (recovery_.offer()) ImGui::OpenPopup("Recover");
    if (ImGui::BeginPopupModal("Recover", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted("Easel did not exit cleanly last time. Open the recovered scene?");
        ImGui::TextDisabled("%s", recovery_.path().c_str());
        if (ImGui::Button("Recover")) {
            openFile(recovery_.path());
            path_.clear(); // a recovered scene has not been saved anywhere yet
            savedRevision_ = ~0ull;
            recovery_.offered();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard")) recovery_.offered(), recovery_.discard(), ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

} // namespace easel::app
