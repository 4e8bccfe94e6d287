#pragma once
// ImGui panels of the editor. No OpenGL here: images arrive as ImTextureID, render statistics as plain rows.
// Panels edit nothing themselves: they return what the user asked for, and the app carries it out through
// the same Editor commands that scripts and tests use.
#include "scene/scene.h"
#include "style/param.h"
#include "style/style.h"

#include <imgui.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace easel::ui {

// ---- debug view and passes ----
struct PassRow {
    std::string name, label;
    bool enabled = true;
    bool skipped = false; // nothing in the scene drives the pass's controls
    double gpuMs = 0.0, cpuMs = 0.0;
    std::vector<float> history;
};
struct TargetRow {
    std::string name, format, description;
    int width = 0, height = 0, copies = 1;
    size_t bytes = 0;
};
struct DebugState {
    std::string target = "output";
    bool channels[4] = {true, true, true, false};
    bool negative = false, srgb = false, lab = false;
    float exposure = 1.0f;
};
struct RenderReport {
    std::vector<PassRow> passes;
    std::vector<TargetRow> targets;
    std::vector<std::string> variants;
    std::vector<std::pair<std::string, std::string>> diagnostics; // variant, log
    size_t shaderCompiles = 0;
    size_t framesRendered = 0;
    size_t redraws = 0, redrawsLastSecond = 0; // editor frames drawn (rendered or re-presented)
    size_t frameBytesUploaded = 0;             // by the last rendered frame
    size_t textureBytes = 0, textureCount = 0; // the targets' textures (shared ones counted once)
    size_t primitivesUploaded = 0, controlRangeUploads = 0, bytesUploaded = 0;
    size_t paintedBytes = 0, paintedMaps = 0, meshMaps = 0;
    std::vector<std::string> liveControls; // channels something in the scene drives (scene/live_controls.h)
    size_t passesSkipped = 0;
    size_t parametersBaked = 0; // compiled into the passes' programs (render::Renderer::setBakePolicy)
    std::vector<float> frameMs; // the last rendered frames' times, oldest first
};
struct DebugActions {
    std::vector<std::pair<std::string, bool>> passToggles;
    bool reloadShaders = false;
    bool viewChanged = false;
};
DebugActions drawDebugPanel(const RenderReport& report, DebugState& state);
// Shader errors, shown over the viewport so that they are seen, not only in a terminal.
void drawShaderErrors(const RenderReport& report);

// ---- declared parameters ----
struct ParamEdit {
    std::string name;
    ParamValue value;
    bool commit = false; // the edit ended (slider released, Enter): make it one undo step
};
// One widget per declaration, grouped by ParamDecl::group; `labelFor` lets a style rename nothing here but
// lets callers add suffixes (units).
// Keyed parameters are marked: a diamond left of the widget (filled on a key's frame, hollow between keys)
// and the key frames in its tooltip.
struct ParamKeyMarks {
    std::map<std::string, std::vector<int>> frames; // keyed parameter -> its key frames (keyedParams)
    int current = 0;                                // the timeline's frame
};
std::vector<ParamEdit> drawParamSet(const ParamSet& set, const ParamValues& values, const char* id,
                                    const ParamKeyMarks* keys = nullptr);
// The control channels of a style: for each, its effect name, the scene-wide offset and NoiseFX a style
// preset set (Stylization::controls, added to every painterly object's N + M + P), or "not used by this
// style" for a channel the style ignores. Read-only: a style preset sets them.
void drawSceneControls(const StyleDecl& style, const Stylization::Controls& controls);

// ---- scene ----
struct OutlinerActions {
    // A row clicked: alone it selects the node only; with Ctrl it toggles the node in the selection; with
    // Shift it selects every row from the last row clicked without Shift (the anchor) to this one.
    std::optional<int> select;
    bool toggle = false, range = false;
    std::vector<int> rows; // the nodes in the order their rows are shown
    std::optional<int> toggleVisible;
    std::optional<std::pair<int, std::string>> rename;
    std::optional<int> frame;
};
// `renameNode` (>= 0): open that node's rename field (F2, Edit > Rename).
OutlinerActions drawOutliner(const Scene& scene, const std::vector<int>& selection, int renameNode = -1);

struct TransformEdit {
    int node = -1;
    Transform transform;
    bool commit = false;
};
std::optional<TransformEdit> drawTransform(const Scene& scene, int node);

// ---- status ----
struct StatusInfo {
    int viewportW = 0, viewportH = 0, internalW = 0, internalH = 0;
    float renderScale = 1.0f;
    double frameMs = 0.0, gpuMs = 0.0;
    size_t targetBytes = 0, targetCount = 0;
    std::string style, message;
    bool modified = false;
};
void drawStatusBar(const StatusInfo& info, float height);

std::string formatBytes(size_t bytes);

// ---- help ----
// The shortcut list (Help > Keyboard shortcuts, F1) and where the documentation is; `open` is set while
// the window shows.
void drawHelpWindow(bool& open, const std::string& docsFolder);
// Import warnings of the open scene as a readable list (one row each, with the element's name).
void drawWarningsWindow(bool& open, const std::string& file, const std::vector<std::string>& warnings);

} // namespace easel::ui
