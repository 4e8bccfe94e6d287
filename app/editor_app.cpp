#include "editor_app.h"

#include "editor_window.h"

#include "item_rects.h"

#include <imgui_internal.h> // ClosePopupsExceptModals

#include "io/colour.h"
#include "io/image.h"
#include "scene_source.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace easel::app {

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

EditorApp::EditorApp(const Options& o)
    : options_(o), window_(1600, 900, "Easel"), shaders_(shaderRoot()), renderer_(shaders_),
      scene_(openScene(o.scene)), editor_(scene_) {
    applyOverrides(scene_, o);
    path_ = o.scene;
    camera_ = framedCamera(scene_);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    installInputCallbacks();
    ImGui_ImplGlfw_InitForOpenGL(window_.window(), true);
    ImGui_ImplOpenGL3_Init("#version 450");
    settingsPath_ = editorSettingsPath();
    std::string settingsProblem;
    settings_ = savedSettings_ = loadEditorSettings(settingsPath_, &settingsProblem);
    leftW_ = settings_.leftPanelWidth, rightW_ = settings_.rightPanelWidth;
    editor_.autoKey = settings_.autoKey;
    recovery_.start();
    if (!path_.empty()) recent_.add(path_);
    editor_.evaluateKeys();
    playheadIntoRange();
    applyViewTransform();
    if (!settingsProblem.empty()) setMessage(settingsProblem);
}

void EditorApp::syncSettings() {
    settings_.leftPanelWidth = leftW_, settings_.rightPanelWidth = rightW_;
    settings_.autoKey = editor_.autoKey;
    // Not in the middle of a drag (a panel edge, a checkbox held): once, when it ends.
    if (settings_ == savedSettings_ || ImGui::IsAnyMouseDown()) return;
    try {
        saveEditorSettings(settingsPath_, settings_);
    } catch (const std::exception& e) {
        setMessage(std::string("cannot keep the editor's settings: ") + e.what());
    }
    savedSettings_ = settings_;
}

void EditorApp::applyViewTransform() {
    // The display's view transform of the config `easel render` uses (--ocio, else $OCIO, else the built-in
    // sRGB one, whose display shows Easel's colour as it is).
    try {
        const ColourConfig config = ColourConfig::select(options_.ocio);
        const ColourTransform view = config.toDisplay();
        if (!view.identity()) {
            constexpr int kLutSize = 33;
            renderer_.setViewTransform(view.lut(kLutSize), kLutSize);
            setMessage("view transform: " + view.description() + " (" + config.source() + ")");
        }
    } catch (const std::exception& e) {
        setMessage(std::string("view transform: ") + e.what() + "; showing colour as it is");
    }
}

EditorApp::~EditorApp() {
    // A File > Render still running owns GL objects: it ends (its last frame written) while the context
    // it was made in is still there; the members after it, the window among them, go before it.
    if (renderJob_) renderJob_->cancel(), renderJob_->finish(), renderJob_.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

ui::RenderReport EditorApp::report() const {
    ui::RenderReport r;
    for (const auto& t : renderer_.graph().timings())
        r.passes.push_back({t.name,
                            t.label,
                            t.enabled,
                            t.skipped,
                            t.gpuMs,
                            t.cpuMs,
                            {t.gpuHistory.begin(), t.gpuHistory.end()}});
    for (const auto& t : renderer_.graph().targets())
        r.targets.push_back({t.name, gpu::formatName(render::toGpuFormat(t.format)), t.description,
                             t.extent.width, t.extent.height, t.copies, t.bytes});
    r.variants = shaders_.variantNames();
    for (const auto& d : shaders_.diagnostics()) r.diagnostics.emplace_back(d.variant, d.log);
    auto c = renderer_.counts();
    r.shaderCompiles = c.shaderCompiles;
    r.liveControls = controlNames(renderer_.liveControls());
    r.passesSkipped = c.passesSkipped;
    r.parametersBaked = c.parametersBaked;
    r.framesRendered = c.framesRendered;
    r.primitivesUploaded = c.uploads.primitivesUploaded;
    r.controlRangeUploads = c.uploads.controlRangeUploads;
    r.bytesUploaded = c.uploads.bytesUploaded;
    r.frameBytesUploaded = c.frameBytesUploaded;
    r.textureBytes = renderer_.graph().targetBytes();
    r.textureCount = renderer_.graph().textureCount();
    r.redraws = redraws_;
    const auto now = Clock::now();
    r.redrawsLastSecond =
        static_cast<size_t>(std::count_if(redrawTimes_.begin(), redrawTimes_.end(), [&](Clock::time_point t) {
            return now - t < std::chrono::seconds(1);
        }));
    for (const auto& m : scene_.meshes)
        for (const auto& p : m.primitives) {
            r.paintedBytes += p.painted.bytes();
            for (int k = 0; k < kControlMapCount; ++k)
                r.paintedMaps += p.painted.painted(static_cast<ControlMap>(k));
            r.meshMaps += kControlMapCount;
        }
    r.frameMs.assign(frameTimes_.begin(), frameTimes_.end());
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
    render::DebugView v;
    v.target = debug_.target;
    v.channels = glm::bvec4(debug_.channels[0], debug_.channels[1], debug_.channels[2], debug_.channels[3]);
    v.negative = debug_.negative;
    v.toSrgb = debug_.srgb;
    v.lab = debug_.lab;
    v.exposure = debug_.exposure;
    if (shading_ == Shading::FlatColour) v.target = "colour"; // the framework's painterly albedo, unlit
    if ((brushPanel_.active() && brushPanel_.overlay()) || shading_ == Shading::Controls) {
        v.overlayTarget = std::string(controlMapName(editor_.brush.channel.map)) + "Ctrl";
        v.overlayComponent = editor_.brush.channel.component;
    }
    // The shown targets are kept whole through the frame (never sharing a texture); one that was not
    // kept in the last frame is rendered again rather than shown with another target's data.
    renderer_.keepTargets({v.target, v.overlayTarget});
    for (const std::string& t : {v.target, v.overlayTarget})
        if (renderer_.graph().has(t) && !renderer_.holds(t)) sceneDirty_ = true;
    auto t0 = Clock::now();
    if (sceneDirty_) {
        try {
            renderer_.render(scene_, viewCamera(w, h), {w, h});
        } catch (const std::exception& e) {
            setMessage(e.what());
        }
    }
    {
        render::Renderer::EditorOverlay overlay;
        overlay.scene = &scene_;
        overlay.proxies = showProxies_;
        overlay.selection = editor_.selection();
        presented_ = renderer_.present(v, &overlay).id();
    }
    lastFrameMs_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    ++redraws_;
    redrawTimes_.push_back(Clock::now());
    while (redrawTimes_.size() > 1 && Clock::now() - redrawTimes_.front() > std::chrono::seconds(1))
        redrawTimes_.pop_front();
    frameTimes_.push_back(static_cast<float>(lastFrameMs_));
    if (frameTimes_.size() > 120) frameTimes_.pop_front();
    sceneDirty_ = presentDirty_ = false;
    // Parameters that changed in this frame are uniforms in it; if they hold, one more frame compiles them
    // in (the same image, faster frames from then on: render::Renderer::setBakePolicy).
    if (renderer_.counts().parametersHeldBack > 0) sceneDirty_ = true;
}

void EditorApp::frame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ui::beginItemFrame();
    followCameraNodes();
    if (const size_t lost = editor_.takeLostUnkeyed())
        setMessage("The frame change replaced unkeyed paint on " + std::to_string(lost) +
                   " control map(s) with their keys' values (Auto key keeps such paint)");
    // Escape closes open menus and pop-ups first (the modal dialogs answer it themselves: Cancel).
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE) && ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId))
        ImGui::ClosePopupsExceptModals();
    drawMenu();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float statusH = 26.0f;
    float top = vp->WorkPos.y, height = std::max(vp->WorkSize.y - statusH, 1.0f);
    // Panels never squeeze the viewport below a third of the window.
    leftW_ = std::clamp(leftW_, 180.0f, std::max(vp->WorkSize.x * 0.35f, 180.0f));
    rightW_ = std::clamp(rightW_, 240.0f, std::max(vp->WorkSize.x * 0.45f, 240.0f));
    drawLeftPanel(top, height);
    drawRightPanel(top, height);
    const float viewX = vp->WorkPos.x + leftW_, viewW = std::max(vp->WorkSize.x - leftW_ - rightW_, 1.0f);
    const float timelineH = viewW < 720.0f ? 112.0f : 64.0f; // narrow: the key buttons wrap to more rows
    drawViewport(viewX, top, viewW, std::max(height - timelineH, 1.0f));
    ImGui::SetNextWindowPos(ImVec2(viewX, top + height - timelineH));
    ImGui::SetNextWindowSize(ImVec2(viewW, timelineH));
    ImGui::Begin("Timeline", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse);
    timeline_.draw(editor_, lastParamTarget_, lastParam_);
    ImGui::End();
    handleShortcuts();
    if (closeRequested_) closeRequested_ = false, requestQuit();
    drawModals();
    updateTitle();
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
    int overlayKey = (brushPanel_.active() && brushPanel_.overlay()) || shading_ == Shading::Controls
                         ? editor_.brush.channel.index()
                         : -1;
    if (overlayKey != overlayKey_) presentDirty_ = true, overlayKey_ = overlayKey;
    if (editor_.selection() != shownSelection_) presentDirty_ = true, shownSelection_ = editor_.selection();
    renderSceneIfNeeded(viewportW_, viewportH_);
    int fw = 0, fh = 0;
    window_.framebufferSize(fw, fh);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fw, fh);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    pointerQueue_.clear(); // this frame's input is consumed
    keyTaps_.clear();
    if (modified()) recovery_.maybeAutosave(scene_, path_, editor_.history().revision());
    syncSettings();
}

int EditorApp::run() {
    int exitCode = 0;
    while (!window_.shouldClose() && !quit_) {
        // Render only when something changed: block for events unless work is pending.
        auto now = Clock::now();
        double dt = std::chrono::duration<double>(now - lastTick_).count();
        lastTick_ = now;
        timeline_.advance(editor_, dt);
        const bool loading = pollJobs();
        stepRender();     // a render from the GUI: one renderer call per UI frame
        stepThumbnails(); // and one queued preset thumbnail
        bool busy = renderJob_ || !thumbnailQueue_.empty() || sceneDirty_ || presentDirty_ ||
                    editor_.changes().any() || painting_ || timeline_.playing() || options_.frames > 0 ||
                    (!options_.script.empty() && framesRun_ < 2) || ImGui::IsAnyMouseDown();
        if (busy)
            glfwPollEvents();
        else
            glfwWaitEventsTimeout(loading ? 0.05 : 0.5); // a load in the background: look again soon
        int fw = 0, fh = 0;
        window_.framebufferSize(fw, fh);
        if (fw == 0 || fh == 0) {
            // Minimised: nothing to draw. A close asked from the taskbar brings the window back to ask
            // about unsaved changes; else the loop sleeps between events (a render still steps).
            if (closeRequested_)
                glfwRestoreWindow(window_.window());
            else if (!renderJob_)
                glfwWaitEventsTimeout(0.1);
            continue;
        }
        if (Clock::now() - lastReloadCheck_ > std::chrono::milliseconds(500)) {
            lastReloadCheck_ = Clock::now();
            if (shaders_.reloadChanged() > 0) sceneDirty_ = true;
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
    recovery_.stop(modified()); // unsaved work at exit keeps its autosave
    return exitCode;
}

Image EditorApp::windowImage(bool viewportOnly) const {
    // The window image as the user sees it (read from the back buffer before it is swapped).
    int fw = 0, fh = 0;
    window_.framebufferSize(fw, fh);
    int x0 = 0, y0 = 0, w = fw, h = fh; // top-left origin
    if (viewportOnly) {
        // The viewport's pixels: where frame() drew the presented image, in framebuffer pixels.
        float sx = 1.0f, sy = 1.0f;
        glfwGetWindowContentScale(window_.window(), &sx, &sy);
        const float fx = viewportOrigin_.x * sx, fy = viewportOrigin_.y * sy;
        x0 = static_cast<int>(std::lround(fx));
        y0 = static_cast<int>(std::lround(fy));
        w = viewportW_;
        h = viewportH_;
        if (std::abs(fx - static_cast<float>(x0)) > 1e-3f || std::abs(fy - static_cast<float>(y0)) > 1e-3f)
            throw std::runtime_error("the viewport does not start on a whole pixel");
        if (w <= 0 || h <= 0 || x0 < 0 || y0 < 0 || x0 + w > fw || y0 + h > fh)
            throw std::runtime_error("the viewport is empty or not inside the window");
    }
    std::vector<unsigned char> px(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x0, fh - y0 - h, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 4;
    img.pixels.resize(px.size());
    const size_t row = static_cast<size_t>(w) * 4;
    for (size_t y = 0; y < static_cast<size_t>(h); ++y)
        for (size_t i = 0; i < row; ++i)
            img.pixels[y * row + i] = px[(static_cast<size_t>(h) - 1 - y) * row + i] / 255.0f;
    return img;
}

void EditorApp::saveWindowImage(const std::string& path) {
    writeImage(path, windowImage(false));
}

int runEditor(const Options& options) {
    // The editor is a window: without a display GLFW cannot start. A script says how to run it instead.
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if (!options.script.empty() && (!x11 || !*x11) && (!wayland || !*wayland))
        throw std::runtime_error(
            "--script needs a display for the editor window that runs it (DISPLAY is not "
            "set); run it under xvfb-run (xvfb-run -a easel --script FILE), or run its "
            "model ops headless with the Python module: easel.run_script(scene, FILE) "
            "(docs/python.md)");
    EditorApp app(options);
    return app.run();
}

} // namespace easel::app
