#include "editor_window.h"

#include "io/scene_io.h"
#include "scene/primitives.h"
#include "scene_source.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>

namespace easel::app {

void EditorApp::replaceScene(Scene scene, const std::string& path) {
    scene_ = std::move(scene);
    editor_.sceneReplaced();
    renderer_.invalidateScene();
    editor_.evaluateKeys();
    path_ = path;
    savedRevision_ = editor_.history().stateId();
    camera_ = scene_.editorView.value_or(framedCamera(scene_));
    // Nothing of the previous scene's session state carries over: the debug view goes back to the output
    // (a control target of the old scene would leave the viewport black), half-done edits and messages go.
    debug_ = ui::DebugState{};
    lookThrough_ = -1;
    timeline_ = TimelinePanel{};
    pointerStroke_.reset();
    gizmo_.reset();
    gizmoHover_ = GizmoHandle::None;
    painting_ = false;
    lastParam_.clear();
    lastParamTarget_ = "style";
    styleEdit_.reset();
    transformEdit_.reset();
    materialEdit_.reset();
    message_.clear();
    playheadIntoRange();
    sceneDirty_ = presentDirty_ = true;
}

ViewCamera EditorApp::viewCamera(int w, int h) const {
    if (lookThrough_ >= 0 && static_cast<size_t>(lookThrough_) < scene_.nodes.size()) {
        const Node& n = scene_.nodes[static_cast<size_t>(lookThrough_)];
        if (n.camera >= 0 && static_cast<size_t>(n.camera) < scene_.cameras.size())
            return viewFromCamera(scene_.cameras[static_cast<size_t>(n.camera)],
                                  scene_.worldMatrices()[static_cast<size_t>(lookThrough_)], w, h);
    }
    return camera_.view(w, h, sceneRadius(scene_));
}

int EditorApp::cameraFromView(const std::string& name) {
    const ViewCamera view = viewCamera(std::max(viewportW_, 1), std::max(viewportH_, 1));
    const int node = editor_.addCameraFromView(view, name);
    setLookThrough(node);
    setMessage("Camera from view: " + scene_.nodes[static_cast<size_t>(node)].name +
               " (looking through it; F12 renders it; Ctrl+Z removes it)");
    return node;
}

void EditorApp::followCameraNodes() {
    // Deleting a node (or undoing that) renumbers the nodes after it: the camera looked through and the
    // render dialog's camera are found again by their glTF camera, which edits never renumber.
    const auto follow = [&](int& node, int& camera) {
        if (node < 0) return true;
        const auto holds = [&](int n) {
            return n >= 0 && static_cast<size_t>(n) < scene_.nodes.size() &&
                   scene_.nodes[static_cast<size_t>(n)].camera >= 0 &&
                   (camera < 0 || scene_.nodes[static_cast<size_t>(n)].camera == camera);
        };
        if (holds(node)) {
            camera = scene_.nodes[static_cast<size_t>(node)].camera;
            return true;
        }
        node = -1;
        for (size_t n = 0; n < scene_.nodes.size() && camera >= 0; ++n)
            if (scene_.nodes[n].camera == camera) node = static_cast<int>(n);
        return node >= 0;
    };
    if (!follow(lookThrough_, lookCamera_)) {
        setMessage("The camera looked through is gone: the view is the editor camera's");
        sceneDirty_ = true;
    } else if (lookThrough_ >= 0 && lookThrough_ != lookThroughShown_) {
        sceneDirty_ = true;
    }
    lookThroughShown_ = lookThrough_;
    follow(renderCamera_, renderCameraIndex_);
}

void EditorApp::setLookThrough(int node) {
    lookThrough_ = node;
    lookCamera_ = node >= 0 && static_cast<size_t>(node) < scene_.nodes.size()
                      ? scene_.nodes[static_cast<size_t>(node)].camera
                      : -1;
    sceneDirty_ = true;
    if (node >= 0)
        setMessage("Looking through " + scene_.nodes[static_cast<size_t>(node)].name +
                   " (navigating returns to the editor camera from here)");
}

void EditorApp::leaveLookThrough() {
    if (lookThrough_ < 0) return;
    if (static_cast<size_t>(lookThrough_) < scene_.nodes.size()) {
        const glm::mat4 world = scene_.worldMatrices()[static_cast<size_t>(lookThrough_)];
        const glm::vec3 eye(world[3]);
        const glm::vec3 forward = glm::normalize(-glm::vec3(world[2]));
        glm::vec3 centre = eye + forward;
        float radius = 1.0f;
        if (auto b = scene_.bounds())
            centre = (b->min + b->max) * 0.5f, radius = glm::length(b->max - b->min) * 0.5f;
        if (std::isfinite(forward.x) && std::isfinite(eye.x)) {
            camera_.distance = std::max(glm::dot(centre - eye, forward), 0.1f * radius);
            camera_.target = eye + forward * camera_.distance;
            camera_.pitch = std::asin(std::clamp(forward.y, -1.0f, 1.0f));
            camera_.yaw = std::atan2(-forward.x, -forward.z);
            const Node& n = scene_.nodes[static_cast<size_t>(lookThrough_)];
            if (n.camera >= 0 && static_cast<size_t>(n.camera) < scene_.cameras.size())
                camera_.yfov = scene_.cameras[static_cast<size_t>(n.camera)].yfov;
        }
    }
    if (lookThrough_ >= 0 && static_cast<size_t>(lookThrough_) < scene_.nodes.size())
        setMessage("Back to the editor camera, from where " +
                   scene_.nodes[static_cast<size_t>(lookThrough_)].name +
                   " looked (View > Look through returns to it)");
    lookThrough_ = -1;
}

void EditorApp::newScene() {
    replaceScene(Scene{}, "");
    setMessage("New scene");
}

void EditorApp::requestQuit() {
    if (renderJob_ && renderJob_->running()) {
        askStopRender_ = true; // File > Render is still writing frames: ask before they stop
        return;
    }
    requestDiscard([this] {
        recovery_.discard(); // the user chose to leave without saving: the autosave goes too
        quit_ = true;
    });
}

void EditorApp::updateTitle() {
    // "name.glb * - Easel": the file and a modified mark, as desktop applications show them.
    std::string name = path_.empty() ? "untitled" : std::filesystem::path(path_).filename().string();
    std::string title = name + (modified() ? " *" : "") + " - Easel";
    if (title != title_) glfwSetWindowTitle(window_.window(), title.c_str()), title_ = title;
}

void EditorApp::openDemo() {
    replaceScene(openScene(""), "");
}

void EditorApp::setBrowserBookmarks() {
    namespace fs = std::filesystem;
    std::vector<std::pair<std::string, std::string>> marks;
    if (const char* home = std::getenv("HOME"); home && *home) marks.emplace_back("Home", home);
    if (!path_.empty()) marks.emplace_back("Scene folder", fs::absolute(path_).parent_path().string());
    std::error_code ec;
    marks.emplace_back("Working folder", fs::current_path(ec).string());
    for (const auto& f : recent_.files()) {
        std::string dir = fs::path(f).parent_path().string();
        bool seen = false;
        for (const auto& m : marks) seen = seen || m.second == dir;
        if (!seen) marks.emplace_back(fs::path(dir).filename().string() + " (recent)", dir);
    }
    browser_.setBookmarks(std::move(marks));
}

std::string EditorApp::startFolder() const {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!path_.empty()) {
        const fs::path dir = fs::absolute(path_, ec).parent_path();
        if (!ec && fs::is_directory(dir, ec)) return dir.string();
    }
    if (!settings_.lastFolder.empty() && fs::is_directory(settings_.lastFolder, ec))
        return settings_.lastFolder;
    if (const char* home = std::getenv("HOME"); home && *home && fs::is_directory(home, ec)) return home;
    return fs::current_path(ec).string();
}

const char* EditorApp::shadingName(Shading s) {
    switch (s) {
    case Shading::Style:
        return "Style";
    case Shading::Framework:
        return "Framework (no style)";
    case Shading::FlatColour:
        return "Flat colour";
    case Shading::Controls:
        return "Control overlay";
    }
    return "Style";
}

void EditorApp::setShading(Shading s) {
    shading_ = s;
    // The framework alone renders the scene's lighting and paper without a style's passes; flat colour
    // shows its albedo target. The scene keeps its style: this is how the viewport looks, not an edit.
    renderer_.setStyleOverride(s == Shading::Framework || s == Shading::FlatColour ? "framework" : "");
    sceneDirty_ = presentDirty_ = true;
}

void EditorApp::setStandardView(int view, bool opposite) {
    if (lookThrough_ >= 0) leaveLookThrough();
    constexpr float kHalfPi = 1.5707963f, kTop = 1.55f; // the orbit camera's pitch limit
    if (view == 2) {
        camera_.yaw = 0.0f;
        camera_.pitch = opposite ? kTop : -kTop;
    } else {
        camera_.pitch = 0.0f;
        camera_.yaw = (view == 1 ? kHalfPi : 0.0f) + (opposite ? 2.0f * kHalfPi : 0.0f);
    }
    // Orthographic, as Maya's front/side/top cameras and Blender's auto perspective: orbiting away returns
    // to perspective.
    if (!camera_.orthographic) camera_.orthographic = standardOrtho_ = true;
    sceneDirty_ = true;
}

void EditorApp::addBookmark() {
    if (lookThrough_ >= 0) leaveLookThrough(); // the bookmark keeps the view as it is now
    std::vector<Scene::ViewBookmark> marks = scene_.viewBookmarks;
    std::string name;
    for (size_t k = marks.size() + 1;; ++k) {
        name = "View " + std::to_string(k);
        if (std::none_of(marks.begin(), marks.end(), [&](const auto& m) { return m.name == name; })) break;
    }
    marks.push_back({name, camera_});
    if (auto err = editor_.setViewBookmarks(std::move(marks), "Add bookmark " + name))
        setMessage(*err);
    else
        setMessage("bookmark " + name + " added (Ctrl+" + std::to_string(scene_.viewBookmarks.size()) +
                   " goes back to it)");
}

void EditorApp::goToBookmark(size_t index) {
    if (index >= scene_.viewBookmarks.size()) return;
    if (lookThrough_ >= 0) leaveLookThrough();
    camera_ = scene_.viewBookmarks[index].camera;
    sceneDirty_ = true;
}

void EditorApp::drawBookmarksMenu() {
    if (!ImGui::BeginMenu("Bookmarks")) return;
    if (ImGui::MenuItem("Add bookmark", "Ctrl+B")) addBookmark();
    const auto& marks = scene_.viewBookmarks;
    if (marks.empty()) ImGui::TextDisabled("(none yet: saved with the scene)");
    for (size_t i = 0; i < marks.size(); ++i) {
        const std::string keys = i < 9 ? "Ctrl+" + std::to_string(i + 1) : std::string();
        if (ImGui::MenuItem(marks[i].name.c_str(), keys.empty() ? nullptr : keys.c_str())) goToBookmark(i);
    }
    if (!marks.empty() && ImGui::BeginMenu("Delete")) {
        for (size_t i = 0; i < marks.size(); ++i)
            if (ImGui::MenuItem(marks[i].name.c_str())) {
                std::vector<Scene::ViewBookmark> left = marks;
                const std::string name = left[i].name;
                left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
                if (auto err = editor_.setViewBookmarks(std::move(left), "Delete bookmark " + name))
                    setMessage(*err);
                break;
            }
        ImGui::EndMenu();
    }
    ImGui::EndMenu();
}

void EditorApp::showOpenBrowser() {
    setBrowserBookmarks();
    browserIntent_ = BrowserIntent::Open;
    browser_.open("Open scene", startFolder(), {".gltf", ".glb", ".obj", ".ply", ".off", ".stl"}, false);
}

bool EditorApp::savesInPlace() const {
    const auto ext = std::filesystem::path(path_).extension();
    return !path_.empty() && (ext == ".gltf" || ext == ".glb");
}

void EditorApp::save() {
    // A new, demo or imported (OBJ, PLY, ...) scene has no glTF file of its own yet: ask where.
    if (savesInPlace())
        saveTo(path_);
    else
        saveAs();
}

void EditorApp::saveAs() {
    setBrowserBookmarks();
    browserIntent_ = BrowserIntent::SaveAs;
    browser_.open("Save scene as", startFolder(), {".gltf", ".glb"}, true,
                  path_.empty() ? "scene.glb" : std::filesystem::path(path_).stem().string() + ".glb");
}

void EditorApp::playheadIntoRange() {
    // A scene opens with the playhead inside its timeline (time 0 is frame 0, before a 1..120 range).
    const Timeline& t = scene_.timeline;
    const double frame = std::round(t.time * (t.fps > 0.0 ? t.fps : 24.0));
    if (frame < t.firstFrame || frame > t.lastFrame) editor_.setFrame(t.firstFrame);
}

void EditorApp::recover() {
    const std::string file = recovery_.path(), source = recovery_.crashedScenePath();
    try {
        // When the autosave was made: changes after it (its last seconds) are not in it.
        std::string when = "its last autosave";
        std::error_code ec;
        const auto written = std::filesystem::last_write_time(file, ec);
        if (!ec) {
            const auto t = std::chrono::system_clock::to_time_t(std::chrono::file_clock::to_sys(written));
            char buf[32];
            if (std::strftime(buf, sizeof buf, "%H:%M:%S", std::localtime(&t)))
                when = std::string("its last autosave, at ") + buf;
        }
        replaceScene(loadScene(file), source);
        savedRevision_ = ~0ull; // the recovered changes are not in any file yet
        if (!source.empty()) recent_.add(source);
        setMessage("Recovered " + (source.empty() ? std::string("an untitled scene") : source) + " as of " +
                   when + " (Easel autosaves within seconds of each change); save to keep it");
    } catch (const std::exception& e) {
        setMessage(std::string("Recovery failed: ") + e.what());
    }
    recovery_.offered();
}

void EditorApp::openFile(const std::string& path) {
    try {
        openLoaded(loadScene(path), path); // the open scene stays untouched if loading throws
    } catch (const std::exception& e) {
        setMessage(e.what());
    }
}

void EditorApp::openLoaded(Scene scene, const std::string& path) {
    {
        replaceScene(std::move(scene), path);
        recent_.add(path);
        setMessage("Opened " + path +
                   (scene_.warnings.empty() ? ""
                                            : " (" + std::to_string(scene_.warnings.size()) +
                                                  " warnings: Help > Import warnings)"));
        showWarnings_ = !scene_.warnings.empty(); // shown as a list, with the elements they name
    }
}

void EditorApp::saveTo(const std::string& path) {
    try {
        scene_.editorView = camera_; // the view is saved with the scene and restored on open
        saveScene(scene_, path);
        path_ = path;
        savedRevision_ = editor_.history().stateId();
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

void EditorApp::frameNodes(const std::vector<int>& nodes) {
    // The selection's world bounds (the whole scene when nothing is selected), seen from the current
    // direction: framing never turns the view.
    const auto world = scene_.worldMatrices();
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (int n : nodes) {
        if (n < 0 || static_cast<size_t>(n) >= scene_.nodes.size()) continue;
        const Node& node = scene_.nodes[static_cast<size_t>(n)];
        if (node.mesh < 0 || static_cast<size_t>(node.mesh) >= scene_.meshes.size()) continue;
        for (const auto& p : scene_.meshes[static_cast<size_t>(node.mesh)].primitives)
            for (auto v : p.mesh.vertices()) {
                auto q = p.mesh.point(v);
                glm::vec3 w(world[static_cast<size_t>(n)] * glm::vec4(q[0], q[1], q[2], 1.0f));
                if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) continue;
                lo = glm::min(lo, w), hi = glm::max(hi, w);
            }
    }
    if (lo.x > hi.x) {
        auto b = scene_.bounds();
        if (!b) return;
        lo = b->min, hi = b->max;
    }
    camera_.frame(lo, hi);
    sceneDirty_ = true;
}

void EditorApp::createProxy(const std::string& shape) {
    // Proxies write only control values (invisible in renders); each creation is one undo step.
    Transform t;
    t.translation = camera_.target;
    t.scale = glm::vec3(sceneRadius(scene_) * 0.3f);
    if (auto prim = makeProxyPrimitive(shape)) {
        Material m;
        m.name = "Proxy" + shape;
        m.kind = MaterialKind::Proxy;
        editor_.setSelection({editor_.addProxy(m.name, std::move(*prim), t, m)});
    }
}

void EditorApp::createLensProxy() {
    // Built in a scratch scene, then added through the editor so that it is undoable.
    Scene scratch;
    ViewCamera cam = viewCamera(std::max(viewportW_, 1), std::max(viewportH_, 1));
    int n = addLensProxy(scratch, cam);
    const Node& node = scratch.nodes[static_cast<size_t>(n)];
    Primitive prim = scratch.meshes[static_cast<size_t>(node.mesh)].primitives.front();
    Material m = scratch.materials[static_cast<size_t>(prim.material)];
    editor_.setSelection({editor_.addProxy(node.name, std::move(prim), node.transform, m)});
}

} // namespace easel::app
