#include "editor_app.h"

#include "brush_panel.h"
#include "edit/editor.h"
#include "edit/rename_command.h"
#include "edit/script.h"
#include "file_browser.h"
#include "gpu/context.h"
#include "io/image.h"
#include "io/scene_io.h"
#include "material_panel.h"
#include "panels.h"
#include "preset_browser.h"
#include "recovery.h"
#include "render/renderer.h"
#include "scene/primitives.h"
#include "scene_source.h"
#include "style/material_decl.h"
#include "style/preset.h"
#include "thumbnails.h"
#include "timeline_panel.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>

namespace easel::app {
namespace {

using Clock = std::chrono::steady_clock;

std::string shaderRoot() {
    return std::string(EASEL_SOURCE_DIR) + "/shaders";
}

void sectionTitle(const char* text) {
    ImGui::Separator();
    ImGui::TextDisabled("%s", text);
}

float sceneRadius(const Scene& s) {
    auto b = s.bounds();
    return b ? std::max(glm::length(b->max - b->min) * 0.5f, 1e-6f) : 1.0f;
}

class EditorApp {
  public:
    explicit EditorApp(const Options& o)
        : options_(o), window_(1600, 900, "Easel"), shaders_(shaderRoot()), renderer_(shaders_),
          scene_(openScene(o.scene)), editor_(scene_) {
        applyOverrides(scene_, o);
        path_ = o.scene;
        camera_ = framedCamera(scene_);
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window_.window(), true);
        ImGui_ImplOpenGL3_Init("#version 450");
        recovery_.start();
        if (!path_.empty()) recent_.add(path_);
        editor_.evaluateKeys();
    }
    ~EditorApp() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }

    int run();

  private:
    friend class AppScriptHost;
    int runScript();
    void saveWindowImage(const std::string& path);
    void frame();
    void drawMenu();
    void drawLeftPanel(float top, float height);
    void drawRightPanel(float top, float height);
    void drawViewport(float left, float top, float width, float height);
    void handleViewportInput(ImVec2 origin, ImVec2 size);
    void handleShortcuts();
    void renderSceneIfNeeded(int w, int h);
    void openFile(const std::string& path);
    void saveTo(const std::string& path);
    void requestDiscard(std::function<void()> then);
    void drawModals();
    void setMessage(std::string m) { message_ = std::move(m); }
    ViewCamera viewCamera(int w, int h) const { return camera_.view(w, h, sceneRadius(scene_)); }
    ui::RenderReport report() const;
    bool modified() { return editor_.history().revision() != savedRevision_; }

    Options options_;
    gpu::WindowContext window_;
    gpu::ShaderLibrary shaders_;
    render::Renderer renderer_;
    Scene scene_;
    Editor editor_;
    std::string path_;
    OrbitCamera camera_;
    ui::DebugState debug_;
    ui::FileBrowser browser_;
    enum class BrowserIntent { None, Open, SaveAs } browserIntent_ = BrowserIntent::None;
    BrushPanel brushPanel_;
    TimelinePanel timeline_;
    PresetBrowser presets_{shippedPresetFolder(PresetType::Style)};
    MaterialPanel materialPanel_;
    void renderMaterialThumbnail(const Material& material, const std::string& path);
    std::map<std::string, gpu::Texture2D> thumbnails_;
    std::string lastParam_, lastParamTarget_ = "style";
    bool showProxies_ = true;
    int overlayKey_ = -1;
    void drawCreatePanel();
    Clock::time_point lastTick_ = Clock::now();
    ImTextureID thumbnailTexture(const std::string& path);
    void renderThumbnail(const StylePreset& preset, const std::string& path);
    Recovery recovery_;
    RecentFiles recent_;
    std::function<void()> pendingDiscard_;
    bool askDiscard_ = false, quit_ = false;
    bool sceneDirty_ = true, presentDirty_ = true;
    uint64_t seenChanges_ = ~0ull;
    int viewportW_ = 0, viewportH_ = 0;
    ImVec2 viewportOrigin_{0, 0};
    GLuint presented_ = 0;
    double lastFrameMs_ = 0.0;
    Clock::time_point lastReloadCheck_ = Clock::now();
    uint64_t savedRevision_ = 0;
    std::string message_;
    std::optional<ParamValue> dragStart_; // parameter value before a slider drag (live preview)
    std::string dragName_;
    int framesRun_ = 0;
    bool painting_ = false;
    std::optional<Transform> transformBeforeEdit_;
};

ui::RenderReport EditorApp::report() const {
    ui::RenderReport r;
    for (const auto& t : renderer_.graph().timings())
        r.passes.push_back(
            {t.name, t.label, t.enabled, t.gpuMs, t.cpuMs, {t.gpuHistory.begin(), t.gpuHistory.end()}});
    for (const auto& t : renderer_.graph().targets())
        r.targets.push_back({t.name, gpu::formatName(render::toGpuFormat(t.format)), t.description,
                             t.extent.width, t.extent.height, t.copies, t.bytes});
    r.variants = shaders_.variantNames();
    for (const auto& d : shaders_.diagnostics()) r.diagnostics.emplace_back(d.variant, d.log);
    auto c = renderer_.counts();
    r.shaderCompiles = c.shaderCompiles;
    r.framesRendered = c.framesRendered;
    r.primitivesUploaded = c.uploads.primitivesUploaded;
    r.controlRangeUploads = c.uploads.controlRangeUploads;
    r.bytesUploaded = c.uploads.bytesUploaded;
    for (const auto& m : scene_.meshes)
        for (const auto& p : m.primitives) {
            r.paintedBytes += p.painted.bytes();
            for (int k = 0; k < kControlMapCount; ++k)
                r.paintedMaps += p.painted.painted(static_cast<ControlMap>(k));
            r.meshMaps += kControlMapCount;
        }
    return r;
}

void EditorApp::renderSceneIfNeeded(int w, int h) {
    SceneChanges& ch = editor_.changes();
    if (ch.structure) {
        renderer_.invalidateScene();
        sceneDirty_ = true;
    }
    for (const VertexRange& r : ch.painted) {
        if (r.mesh < 0 || static_cast<size_t>(r.mesh) >= scene_.meshes.size()) continue;
        const auto& prims = scene_.meshes[static_cast<size_t>(r.mesh)].primitives;
        if (r.primitive < 0 || static_cast<size_t>(r.primitive) >= prims.size()) continue;
        renderer_.meshes().updateControls(prims[static_cast<size_t>(r.primitive)], r.map, r.first,
                                          r.last - r.first + 1);
    }
    if (ch.any()) sceneDirty_ = true;
    ch.clear();
    if (!sceneDirty_ && !presentDirty_) return;
    if (w <= 0 || h <= 0) return; // minimised: nothing to draw
    auto t0 = Clock::now();
    if (sceneDirty_) {
        try {
            renderer_.render(scene_, viewCamera(w, h), {w, h});
        } catch (const std::exception& e) {
            setMessage(e.what());
        }
    }
    {
        render::DebugView v;
        v.target = debug_.target;
        v.channels =
            glm::bvec4(debug_.channels[0], debug_.channels[1], debug_.channels[2], debug_.channels[3]);
        v.negative = debug_.negative;
        v.toSrgb = debug_.srgb;
        v.lab = debug_.lab;
        v.exposure = debug_.exposure;
        if (brushPanel_.active() && brushPanel_.overlay()) {
            v.overlayTarget = std::string(controlMapName(editor_.brush.channel.map)) + "Ctrl";
            v.overlayComponent = editor_.brush.channel.component;
        }
        presented_ = renderer_.present(v, showProxies_ ? &scene_ : nullptr).id();
    }
    lastFrameMs_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    sceneDirty_ = presentDirty_ = false;
}

void EditorApp::openFile(const std::string& path) {
    try {
        Scene loaded = loadScene(path); // the open scene stays untouched if this throws
        scene_ = std::move(loaded);
        editor_.sceneReplaced();
        renderer_.invalidateScene();
        editor_.evaluateKeys();
        path_ = path;
        savedRevision_ = editor_.history().revision();
        camera_ = framedCamera(scene_);
        recent_.add(path);
        sceneDirty_ = true;
        setMessage(
            "Opened " + path +
            (scene_.warnings.empty() ? "" : " (" + std::to_string(scene_.warnings.size()) + " warnings)"));
    } catch (const std::exception& e) {
        setMessage(e.what());
    }
}

void EditorApp::saveTo(const std::string& path) {
    try {
        saveScene(scene_, path);
        path_ = path;
        savedRevision_ = editor_.history().revision();
        recent_.add(path);
        recovery_.discard();
        setMessage("Saved " + path);
    } catch (const std::exception& e) {
        setMessage(e.what()); // the file on disk is unchanged (atomic save)
    }
}

void EditorApp::requestDiscard(std::function<void()> then) {
    if (!modified()) {
        then();
        return;
    }
    pendingDiscard_ = std::move(then);
    askDiscard_ = true;
}

void EditorApp::drawMenu() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...", "Ctrl+O"))
            requestDiscard([this] {
                browserIntent_ = BrowserIntent::Open;
                browser_.open("Open scene", std::filesystem::path(path_).parent_path().string(),
                              {".gltf", ".glb", ".obj", ".ply", ".off", ".stl"}, false);
            });
        if (ImGui::MenuItem("Open demo scene"))
            requestDiscard([this] {
                scene_ = openScene("");
                editor_.sceneReplaced();
                renderer_.invalidateScene();
                path_.clear();
                savedRevision_ = editor_.history().revision();
                camera_ = framedCamera(scene_);
                sceneDirty_ = true;
            });
        if (ImGui::MenuItem("Save", "Ctrl+S", false, true)) {
            if (path_.empty() || (std::filesystem::path(path_).extension() != ".gltf" &&
                                  std::filesystem::path(path_).extension() != ".glb")) {
                browserIntent_ = BrowserIntent::SaveAs;
                browser_.open("Save scene as", ".", {".gltf", ".glb"}, true, "scene.glb");
            } else {
                saveTo(path_);
            }
        }
        if (ImGui::MenuItem("Save As...")) {
            browserIntent_ = BrowserIntent::SaveAs;
            browser_.open(
                "Save scene as", std::filesystem::path(path_).parent_path().string(), {".gltf", ".glb"}, true,
                path_.empty() ? "scene.glb" : std::filesystem::path(path_).stem().string() + ".glb");
        }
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
    // Proxies write only control values (invisible in renders); each creation is one undo step.
    for (const char* shape : {"sphere", "box", "plane"}) {
        std::string label = std::string("Proxy ") + shape;
        if (ImGui::Button(label.c_str())) {
            Transform t;
            t.translation = camera_.target;
            float r = sceneRadius(scene_) * 0.3f;
            t.scale = glm::vec3(r);
            if (auto prim = makeProxyPrimitive(shape)) {
                Material m;
                m.name = std::string("Proxy") + shape;
                m.kind = MaterialKind::Proxy;
                editor_.setSelection({editor_.addProxy(m.name, std::move(*prim), t, m)});
            }
        }
        ImGui::SameLine();
    }
    if (ImGui::Button("Lens")) {
        // Built in a scratch scene, then added through the editor so that it is undoable.
        Scene scratch;
        ViewCamera cam = viewCamera(std::max(viewportW_, 1), std::max(viewportH_, 1));
        int n = addLensProxy(scratch, cam);
        const Node& node = scratch.nodes[static_cast<size_t>(n)];
        Primitive prim = scratch.meshes[static_cast<size_t>(node.mesh)].primitives.front();
        Material m = scratch.materials[static_cast<size_t>(prim.material)];
        editor_.setSelection({editor_.addProxy(node.name, std::move(prim), node.transform, m)});
    }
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

void EditorApp::handleViewportInput(ImVec2 origin, ImVec2 size) {
    ImGuiIO& io = ImGui::GetIO();
    bool hovered = ImGui::IsItemHovered();
    ImVec2 m = io.MousePos;
    glm::vec2 uv((m.x - origin.x) / std::max(size.x, 1.0f), (m.y - origin.y) / std::max(size.y, 1.0f));
    if (hovered && io.KeyAlt) {
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left))
            camera_.orbit(-io.MouseDelta.x * 0.01f, -io.MouseDelta.y * 0.01f);
        else if (ImGui::IsMouseDown(ImGuiMouseButton_Middle))
            camera_.pan(io.MouseDelta.x, io.MouseDelta.y, static_cast<int>(size.y));
        else if (ImGui::IsMouseDown(ImGuiMouseButton_Right))
            camera_.dolly((io.MouseDelta.x - io.MouseDelta.y) * 0.01f);
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) sceneDirty_ = true;
        return;
    }
    if (hovered && io.MouseWheel != 0.0f) camera_.dolly(io.MouseWheel * 0.15f), sceneDirty_ = true;
    ViewCamera cam = viewCamera(static_cast<int>(size.x), static_cast<int>(size.y));
    if (brushPanel_.active()) {
        // The brush: LMB paints; it yields to the UI (ImGui reports the item as hovered only when no window
        // covers it).
        if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
            editor_.beginStroke();
            painting_ = true;
        }
        if (painting_ && ImGui::IsMouseDown(ImGuiMouseButton_Left)) editor_.strokeTo(cam, uv);
        if (painting_ && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
            editor_.endStroke();
            painting_ = false;
        }
        if (hovered) brushPanel_.drawCursor(editor_, cam, uv, origin, size);
        return;
    }
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        // Click selects the object under the cursor (empty space clears the selection).
        std::vector<int> none;
        auto saved = editor_.selection();
        editor_.setSelection(none);
        auto hit = editor_.pick(cam.rayThrough(uv));
        if (hit) {
            std::vector<int> sel = io.KeyShift || io.KeyCtrl ? saved : std::vector<int>{};
            sel.push_back(hit->node);
            editor_.setSelection(sel);
        }
    }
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

void EditorApp::handleShortcuts() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput) return;
    bool ctrl = io.KeyCtrl;
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) io.KeyShift ? editor_.redo() : editor_.undo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) editor_.redo();
    if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S) && !path_.empty()) saveTo(path_);
    if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_F)) camera_ = framedCamera(scene_), sceneDirty_ = true;
    if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_B)) brushPanel_.toggle();
    if (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET)) brushPanel_.scaleRadius(editor_, 1.0f / 1.2f);
    if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET)) brushPanel_.scaleRadius(editor_, 1.2f);
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE) && editor_.inStroke()) editor_.cancelStroke(), painting_ = false;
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

ImTextureID EditorApp::thumbnailTexture(const std::string& path) {
    auto it = thumbnails_.find(path);
    if (it == thumbnails_.end()) {
        gpu::Texture2D tex;
        try {
            Image img = readImage(path);
            std::vector<float> rgba(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4,
                                    1.0f);
            for (size_t i = 0, n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height); i < n;
                 ++i)
                for (size_t c = 0; c < 4 && c < static_cast<size_t>(img.channels); ++c)
                    rgba[i * 4 + c] = img.pixels[i * static_cast<size_t>(img.channels) + c];
            tex = gpu::Texture2D(img.width, img.height, gpu::Format::RGBA8, true);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            tex.upload(rgba.data(), GL_RGBA, GL_FLOAT);
        } catch (const std::exception&) {
        }
        it = thumbnails_.emplace(path, std::move(tex)).first;
    }
    return it->second ? reinterpret_cast<ImTextureID>(static_cast<intptr_t>(it->second.id())) : ImTextureID{};
}

void EditorApp::renderMaterialThumbnail(const Material& material, const std::string& path) {
    try {
        renderMaterialThumbnailFile(shaders_, scene_.stylization, material, path);
        thumbnails_.erase(path);
    } catch (const std::exception& e) {
        setMessage(e.what());
    }
}

void EditorApp::renderThumbnail(const StylePreset& preset, const std::string& path) {
    try {
        renderStyleThumbnailFile(shaders_, preset, path);
        thumbnails_.erase(path);
    } catch (const std::exception& e) {
        setMessage(e.what());
    }
}

void EditorApp::frame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawMenu();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float statusH = 26.0f, timelineH = 64.0f;
    float top = vp->WorkPos.y, height = std::max(vp->WorkSize.y - statusH, 1.0f);
    drawLeftPanel(top, height);
    drawRightPanel(top, height);
    float viewW = std::max(vp->WorkSize.x - 660, 1.0f);
    drawViewport(300, top, viewW, std::max(height - timelineH, 1.0f));
    ImGui::SetNextWindowPos(ImVec2(300, top + height - timelineH));
    ImGui::SetNextWindowSize(ImVec2(viewW, timelineH));
    ImGui::Begin("Timeline", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
    timeline_.draw(editor_, lastParamTarget_, lastParam_);
    ImGui::End();
    handleShortcuts();
    drawModals();
    ui::StatusInfo s;
    s.viewportW = viewportW_;
    s.viewportH = viewportH_;
    auto scaled = renderer_.graph().scaledExtent();
    s.internalW = scaled.width;
    s.internalH = scaled.height;
    s.renderScale = renderer_.renderScale();
    s.frameMs = lastFrameMs_;
    for (const auto& t : renderer_.graph().timings()) s.gpuMs += t.enabled ? t.gpuMs : 0.0;
    s.targetBytes = renderer_.graph().targetBytes();
    s.targetCount = renderer_.graph().targets().size();
    s.style = scene_.stylization.style;
    s.message = message_;
    s.modified = modified();
    ui::drawStatusBar(s, statusH);
    ImGui::Render();

    // The channel overlay follows the brush: re-present when it appears, goes or changes channel.
    int overlayKey = brushPanel_.active() && brushPanel_.overlay() ? editor_.brush.channel.index() : -1;
    if (overlayKey != overlayKey_) presentDirty_ = true, overlayKey_ = overlayKey;
    renderSceneIfNeeded(viewportW_, viewportH_);
    int fw = 0, fh = 0;
    window_.framebufferSize(fw, fh);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fw, fh);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

int EditorApp::run() {
    int exitCode = 0;
    while (!window_.shouldClose() && !quit_) {
        // Render only when something changed: block for events unless work is pending.
        auto now = Clock::now();
        double dt = std::chrono::duration<double>(now - lastTick_).count();
        lastTick_ = now;
        timeline_.advance(editor_, dt);
        bool busy = sceneDirty_ || presentDirty_ || editor_.changes().any() || painting_ ||
                    timeline_.playing() || options_.frames > 0 ||
                    (!options_.script.empty() && framesRun_ < 2) || ImGui::IsAnyMouseDown();
        if (busy)
            glfwPollEvents();
        else
            glfwWaitEventsTimeout(0.5);
        int fw = 0, fh = 0;
        window_.framebufferSize(fw, fh);
        if (fw == 0 || fh == 0) continue; // minimised: nothing to draw, nothing to crash on
        if (Clock::now() - lastReloadCheck_ > std::chrono::milliseconds(500)) {
            lastReloadCheck_ = Clock::now();
            if (shaders_.reloadChanged() > 0 || !shaders_.diagnostics().empty()) sceneDirty_ = true;
            if (modified()) recovery_.maybeAutosave(scene_);
        }
        frame();
        ++framesRun_;
        if (!options_.script.empty() && framesRun_ == 2) {
            // The window is up and the viewport has its size: run the script through the editor.
            window_.swapBuffers();
            exitCode = runScript();
            if (exitCode != 0 || quit_ || options_.frames == 0) break;
            continue;
        }
        bool last = options_.frames > 0 && framesRun_ >= options_.frames;
        if (last) {
            if (!options_.screenshot.empty()) saveWindowImage(options_.screenshot);
            break;
        }
        window_.swapBuffers();
    }
    recovery_.stop();
    return exitCode;
}

void EditorApp::saveWindowImage(const std::string& path) {
    // The window image as the user sees it (read from the back buffer before it is swapped).
    int fw = 0, fh = 0;
    window_.framebufferSize(fw, fh);
    std::vector<unsigned char> px(static_cast<size_t>(fw) * static_cast<size_t>(fh) * 4);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    Image img;
    img.width = fw;
    img.height = fh;
    img.channels = 4;
    img.pixels.resize(px.size());
    const size_t row = static_cast<size_t>(fw) * 4;
    for (size_t y = 0; y < static_cast<size_t>(fh); ++y)
        for (size_t i = 0; i < row; ++i)
            img.pixels[y * row + i] = px[(static_cast<size_t>(fh) - 1 - y) * row + i] / 255.0f;
    writeImage(path, img);
}

// Script commands that need the application, carried out by the same code paths as the menus.
class AppScriptHost : public ScriptHost {
  public:
    explicit AppScriptHost(EditorApp& app) : app_(app) {}
    EditError appCommand(const std::string& op, const nlohmann::json& command) override {
        auto path = [&]() -> std::string {
            if (!command.contains("path") || !command["path"].is_string())
                throw std::runtime_error("missing string field 'path'");
            return command["path"].get<std::string>();
        };
        try {
            if (op == "open") {
                std::string p = path();
                app_.message_.clear();
                app_.openFile(p);
                if (app_.path_ != p) return app_.message_;
                return std::nullopt;
            }
            if (op == "save") {
                std::string p = path();
                uint64_t before = app_.savedRevision_;
                app_.savedRevision_ = ~0ull;
                app_.saveTo(p);
                if (app_.savedRevision_ == ~0ull) {
                    app_.savedRevision_ = before;
                    return app_.message_;
                }
                return std::nullopt;
            }
            if (op == "screenshot") {
                std::string p = path();
                app_.sceneDirty_ = true;
                app_.renderSceneIfNeeded(app_.viewportW_, app_.viewportH_);
                writeImage(p, app_.renderer_.readPresented());
                return std::nullopt;
            }
            if (op == "quit") {
                app_.quit_ = true;
                return std::nullopt;
            }
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return "unknown command '" + op + "'";
    }
    std::optional<ViewCamera> viewCamera() override {
        return app_.viewCamera(std::max(app_.viewportW_, 1), std::max(app_.viewportH_, 1));
    }
    void afterCommand() override {
        // Each command shows in the real window, as if the user had done it.
        glfwPollEvents();
        app_.frame();
        app_.window_.swapBuffers();
    }

  private:
    EditorApp& app_;
};

int EditorApp::runScript() {
    AppScriptHost host(*this);
    ScriptRunner runner(editor_, &host);
    ScriptResult r = runner.runFile(options_.script);
    for (const auto& w : r.warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
    if (!r.ok) {
        std::fprintf(stderr, "easel: %s\n", r.error.c_str());
        return 1;
    }
    return 0;
}

} // namespace

int runEditor(const Options& options) {
    EditorApp app(options);
    return app.run();
}

} // namespace easel::app
