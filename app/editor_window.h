#pragma once
// The editor application: one window tying the model (Editor), the renderer and the panels together.
// Its code lives by concern:
//   editor_app.cpp          construction, the frame loop, rendering on change, window screenshots
//   editor_input.cpp        viewport mouse input (camera, brush, picking) and keyboard shortcuts
//   editor_actions.cpp      file and scene actions (open, save, demo, proxies), shared by menus and scripts
//   editor_panels.cpp       the menu bar, side panels, viewport window and modal dialogs
//   editor_jobs.cpp         work done for the panels outside the frame's render (loads, preset thumbnails)
//   editor_render.cpp       File > Render: the dialog and the render job it steps, one renderer call a frame
//   editor_script_host.cpp  script commands that need the application (open, save, screenshot, quit)
#include "brush_panel.h"
#include "drag_preview.h"
#include "edit/editor.h"
#include "edit/gizmo.h"
#include "edit/pointer_stroke.h"
#include "editor_settings.h"
#include "file_browser.h"
#include "gpu/context.h"
#include "io/preset/preset_file.h"
#include "io/preset/quality_file.h"
#include "material_panel.h"
#include "options.h"
#include "panels.h"
#include "preset_browser.h"
#include "recovery.h"
#include "render/renderer.h"
#include "render_job.h"
#include "style/quality_lights.h"
#include "timeline_panel.h"

#include <imgui.h>

#include <chrono>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace easel::app {

using Clock = std::chrono::steady_clock;

std::string shaderRoot();
void sectionTitle(const char* text);
float sceneRadius(const Scene& s);

class EditorApp {
  public:
    explicit EditorApp(const Options& o);
    ~EditorApp();

    int run();

  private:
    friend class AppScriptHost;
    int runScript();
    void saveWindowImage(const std::string& path);
    // The window's back buffer as drawn by the last frame(): the whole window, or only the viewport's
    // pixels (the region the rendered image covers, without panels), row 0 at the top.
    Image windowImage(bool viewportOnly) const;
    void frame();
    void drawMenu();
    void drawLeftPanel(float top, float height);
    void drawRightPanel(float top, float height);
    void drawViewport(float left, float top, float width, float height);
    void handleViewportInput(ImVec2 origin, ImVec2 size);
    void handleShortcuts();
    void renderSceneIfNeeded(int w, int h);
    // Actions (editor_actions.cpp): what menus, shortcuts and scripts do, each in one place.
    void replaceScene(Scene scene, const std::string& path);
    void openFile(const std::string& path); // synchronous (scripts, recovery)
    void openLoaded(Scene scene, const std::string& path);
    // Background work (editor_jobs.cpp): a scene load on a worker thread, with a progress dialog.
    struct LoadJob {
        std::string path;
        uintmax_t bytes = 0;
        Clock::time_point started;
        std::future<Scene> result;
    };
    std::unique_ptr<LoadJob> loadJob_;
    std::vector<std::future<Scene>> abandoned_; // cancelled loads still finishing on their threads
    void openFileInBackground(const std::string& path);
    void cancelLoad();
    // Takes a finished load (waits for it when `wait`); true while one is still running.
    bool pollJobs(bool wait = false);
    void drawJobs();
    // File > Render (editor_render.cpp): an image or sequence through RenderJob, stepped once per UI frame.
    std::unique_ptr<RenderJob> renderJob_;
    RenderRequest renderRequest_;
    bool showRender_ = false, renderSequence_ = false, renderExr_ = false;
    std::vector<std::string> renderAovs_;
    char renderPath_[512] = "";
    std::string renderResult_; // the last render's outcome, shown in the dialog
    bool renderFailed_ = false;
    void openRenderDialog();
    // View > Camera from view: a scene camera where the viewport looks from, looked through at once.
    int cameraFromView(const std::string& name = "Camera");
    // The camera File > Render uses by default: the viewport's (the camera looked through, else the
    // editor's view); `renderCamera_` >= 0 picks a scene camera node instead.
    void setRenderCamera(RenderRequest& r) const;
    std::string renderCameraLabel(const RenderRequest& r) const;
    int renderCamera_ = -1;
    // Starts a render of the open scene (replacing none that runs); returns the problem when refused.
    std::optional<std::string> startRender(const RenderRequest& request);
    void cancelRender();
    // One renderer call of the running render; ends it (and reports) when it is over.
    void stepRender();
    void drawRenderDialog();
    void openDemo();
    void showOpenBrowser();
    void setBrowserBookmarks();
    bool savesInPlace() const;
    void save();
    void saveAs();
    void saveTo(const std::string& path);
    void requestDiscard(std::function<void()> then);
    void createProxy(const std::string& shape);
    void createLensProxy();
    void frameNodes(const std::vector<int>& nodes);
    void drawModals();
    void setMessage(std::string m) { message_ = std::move(m); }
    // The view: through a scene camera node when looking through one (as `easel render` sees the scene),
    // else the editor's orbit camera.
    ViewCamera viewCamera(int w, int h) const;
    int lookThrough_ = -1;                                                 // node with a glTF camera, or -1
    int lookCamera_ = -1, lookThroughShown_ = -1, renderCameraIndex_ = -1; // see followCameraNodes
    // Once a frame: the camera nodes the view and the render dialog use, found again after a renumbering.
    void followCameraNodes();
    void setLookThrough(int node);
    // Navigation while looking through a scene camera continues from that camera's pose in the orbit camera.
    void leaveLookThrough();
    ui::RenderReport report() const;
    bool modified() {
        return editor_.history().stateId() != savedRevision_;
    } // undo back to the save: not modified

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
    PresetBrowser presets_{userPresetFolder(PresetType::Style), shippedPresetFolder(PresetType::Style)};
    MaterialPanel materialPanel_;
    void renderMaterialThumbnail(const Material& material, const std::string& path);
    std::map<std::string, gpu::Texture2D> thumbnails_;
    // Preset thumbnails are queued and rendered one per UI frame (editor_jobs.cpp), with a progress window
    // and Cancel: opening a panel with many missing thumbnails never freezes the window.
    struct ThumbnailTask {
        std::string path;
        std::function<void()> render; // writes the PNG at `path`
    };
    std::deque<ThumbnailTask> thumbnailQueue_;
    size_t thumbnailsQueued_ = 0, thumbnailsDone_ = 0; // since the queue was last empty
    void queueThumbnail(const std::string& path, std::function<void()> render);
    void stepThumbnails(); // renders the next queued thumbnail
    void cancelThumbnails();
    // Queues every material preset's thumbnail (shipped and the artist's) under the open scene's style.
    size_t queueMaterialThumbnails();
    std::string lastParam_, lastParamTarget_ = "style";
    bool showProxies_ = true;
    int overlayKey_ = -1;
    std::vector<int> shownSelection_; // the selection the presented image outlines
    void drawCreatePanel();
    Clock::time_point lastTick_ = Clock::now();
    ImTextureID thumbnailTexture(const std::string& path);
    void renderThumbnail(const StylePreset& preset, const std::string& path);
    Recovery recovery_;
    RecentFiles recent_;
    std::function<void()> pendingDiscard_;   // what "Discard" (or a successful "Save") goes on to do
    std::function<void()> pendingAfterSave_; // set while Save As runs on behalf of the unsaved-changes prompt
    std::string overwritePath_;              // Save As chose an existing file: confirm first
    bool askDiscard_ = false, askOverwrite_ = false, askStopRender_ = false, quit_ = false;
    std::string title_;
    float leftW_ = 300.0f, rightW_ = 390.0f; // side panel widths (the artist can drag them)
    // Preferences kept between runs (editor_settings.h): written when one changed and no button is held.
    EditorSettings settings_, savedSettings_;
    std::string settingsPath_;
    void syncSettings();
    // Where a file dialog opens: the scene's folder, else the last folder a file was opened from or saved
    // to, else the home folder.
    std::string startFolder() const;
    // The outliner's click (plain, Ctrl toggles, Shift extends from the anchor) as the new selection.
    std::vector<int> outlinerSelection(const ui::OutlinerActions& a);
    int outlinerAnchor_ = -1;
    // The select tool's marquee: a left drag from empty space or an object selects what the box touches
    // (Shift/Ctrl: added to the selection from before the press).
    struct Marquee {
        bool armed = false, dragging = false, add = false;
        glm::vec2 from{0.0f};
        std::vector<int> before;
    };
    Marquee marquee_;
    bool renameRequested_ = false; // F2 / Edit > Rename: the outliner opens the selected node's name field
    // View > Shading: what the viewport shows (a view setting; the scene is unchanged).
    enum class Shading { Style, Framework, FlatColour, Controls };
    Shading shading_ = Shading::Style;
    void setShading(Shading s);
    static const char* shadingName(Shading s);
    // View > Bookmarks: named editor views saved with the scene (each add or delete one undo step).
    void addBookmark();
    // Front (0), right (1) or top (2), or the opposite side: the orbit camera turned about its target.
    void setStandardView(int view, bool opposite);
    bool standardOrtho_ = false; // the orthographic projection is a standard view's, not the artist's choice
    void orbitView(float dx, float dy); // Alt+left or middle drag
    void goToBookmark(size_t index);
    void drawBookmarksMenu();
    bool showHelp_ = false, showWarnings_ = false;
    std::deque<float> frameTimes_;              // the last rendered frames, for the debug panel's graph
    size_t redraws_ = 0;                        // frames that rendered or re-presented the viewport
    std::deque<Clock::time_point> redrawTimes_; // redraws of about the last second
    void updateTitle();
    void newScene();
    void requestQuit();
    bool sceneDirty_ = true, presentDirty_ = true;
    uint64_t seenChanges_ = ~0ull;
    int viewportW_ = 0, viewportH_ = 0;
    ImVec2 viewportOrigin_{0, 0}, viewportSize_{0, 0}; // window coordinates

    // Every primary-button event and cursor motion since the last frame, in window coordinates (GLFW
    // callbacks, editor_input.cpp), so that a slow frame loses no part of a stroke.
    struct RawPointer {
        PointerEvent::Kind kind;
        double x, y;
    };
    std::vector<RawPointer> pointerQueue_;
    // Keys pressed since the last frame (GLFW key callback), with their modifiers; cleared each frame.
    struct KeyTap {
        int key, mods;
    };
    std::vector<KeyTap> keyTaps_;
    double pointerX_ = 0.0, pointerY_ = 0.0; // where the last cursor motion event put the pointer
    bool pointerSeen_ = false;
    PointerStroke pointerStroke_;
    TransformGizmo gizmo_;                       // W / E / R handles on the active node (Q: select)
    GizmoHandle gizmoHover_ = GizmoHandle::None; // the handle under the cursor, drawn highlighted
    void setTool(GizmoMode mode);
    void installInputCallbacks();
    void applyViewTransform(); // the OCIO display view transform, when it is not the identity
    // Opens the crashed session's autosave as the scene it was: its own file name (a save goes there), its
    // changes unsaved; the recovery file is never a recent file.
    void recover();
    void playheadIntoRange(); // a scene opens with the playhead inside its timeline's range
    void queuePointer(PointerEvent::Kind kind, double x, double y);
    std::vector<PointerEvent> viewportPointerEvents() const;
    GLuint presented_ = 0;
    double lastFrameMs_ = 0.0;
    Clock::time_point lastReloadCheck_ = Clock::now();
    uint64_t savedRevision_ = 0;
    std::string message_;
    int framesRun_ = 0;
    bool painting_ = false;
    bool closeRequested_ = false; // the window manager asked to close: ask about unsaved changes first
    // Panel edits (editor_panels.cpp), from the widgets and from the script op "slide": live values while a
    // widget is dragged, then its release (commit), one undo step from the value before the drag.
    void editStyleParam(const ui::ParamEdit& e);
    void editMaterialParam(int material, const ui::ParamEdit& e);
    void editTransform(int node, const Transform& t, bool commit);
    // What the panels' drags preview live, as it was before the drag.
    DragPreview<ParamValues> styleEdit_;
    DragPreview<Transform> transformEdit_;
    DragPreview<Material> materialEdit_; // base colour and material attributes

    // View > Quality: the measured levels of the scene's style (presets/quality/<style>.json), read once
    // per style. A level sets the renderer's settings (view state) and the scene's render scale (an edit).
    void drawQualityMenu();
    // Loads the measured levels of the scene's style when the style changed (menu and scripts).
    void loadQualityLevelsForStyle();
    // A measured level (renderer settings and the scene's render scale), or nullptr: the scene's settings.
    // Returns the error when the render scale cannot be set.
    EditError chooseQuality(const QualityLevel* level);
    std::string qualityStyle_ = "<none>";
    std::optional<QualityLevels> qualityLevels_;
    std::string qualityFile_, qualityError_;
    std::string qualityLevel_; // the level chosen; empty = the scene's settings
};

} // namespace easel::app
