#include "editor_window.h"

#include "edit/script.h"
#include "io/files.h"
#include "io/image.h"
#include "item_rects.h"
#include "scene/message.h"
#include "sequence.h"
#include "synthetic_input.h"

#include <nlohmann/json.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <thread>
#include <variant>

namespace easel::app {

// Script commands that need the application, carried out by the same code paths as the menus.
class AppScriptHost : public ScriptHost {
  public:
    explicit AppScriptHost(EditorApp& app) : app_(app) {}
    EditError appCommand(const std::string& op, const nlohmann::json& command) override {
        // Paths are the script's own: relative ones start at its folder, and each is confined (io/files.h).
        auto pathField = [&]() -> std::string {
            if (!command.contains("path") || !command["path"].is_string())
                throw std::runtime_error("missing string field 'path'");
            return command["path"].get<std::string>();
        };
        auto path = [&]() { return readablePath(pathField()); };
        auto outputPath = [&]() { return writablePath(pathField()); };
        try {
            if (op == "open") {
                std::string p = path();
                app_.message_.clear();
                if (command.value("background", false)) {
                    app_.openFileInBackground(p); // as the File menu does; "wait" or "cancel" follows
                    return std::nullopt;
                }
                app_.openFile(p);
                if (app_.path_ != p) return app_.message_;
                return std::nullopt;
            }
            if (op == "render") return render(command, outputPath());
            if (op == "thumbnails") {
                // {"op":"thumbnails","what":"materials"}: re-renders every material preset's thumbnail under
                // the open scene's style through the panel's queue (one per UI frame), and waits for them.
                if (command.value("what", std::string()) != "materials")
                    return std::string("field 'what': only \"materials\" is supported");
                if (app_.queueMaterialThumbnails() == 0) return std::string("no material presets found");
                while (!app_.thumbnailQueue_.empty()) {
                    app_.stepThumbnails();
                    afterCommand();
                }
                return std::nullopt;
            }
            if (op == "wait") {
                // Until background work is done (a load, a render): its outcome is the command's.
                if (app_.renderJob_) return waitRender();
                if (!app_.loadJob_) return std::nullopt;
                const std::string p = app_.loadJob_->path;
                app_.pollJobs(true);
                if (app_.path_ != p) return app_.message_;
                return std::nullopt;
            }
            if (op == "cancel") {
                if (app_.renderJob_) {
                    app_.cancelRender(); // the frame being written completes; the next step ends the job
                    return waitRender();
                }
                if (!app_.loadJob_) return std::string("nothing is loading or rendering");
                app_.cancelLoad();
                return std::nullopt;
            }
            if (op == "recover") {
                // {"op":"recover"}: the Recover button of the offer a start makes after a crash.
                if (app_.recovery_.path().empty()) return std::string("no recovered scene is offered");
                app_.recover();
                return std::nullopt;
            }
            if (op == "save") {
                // Without "path": File > Save, to the scene's own file (inside the script's folders).
                if (!command.contains("path") && app_.path_.empty())
                    return std::string("the scene has no file yet: give a 'path' (File > Save As)");
                std::string p = command.contains("path") ? outputPath() : writablePath(app_.path_);
                uint64_t before = app_.savedRevision_;
                app_.savedRevision_ = ~0ull;
                app_.saveTo(p);
                if (app_.savedRevision_ == ~0ull) {
                    app_.savedRevision_ = before;
                    return app_.message_;
                }
                return std::nullopt;
            }
            if (op == "screenshot")
                return screenshot(outputPath(), command.value("region", std::string("image")));
            if (op == "look") return look(command);
            if (op == "orbit") {
                // {"op":"orbit","yaw":RAD,"pitch":RAD}: the editor camera turned as Alt+LMB turns it.
                if (!command.value("yaw", nlohmann::json(0.0)).is_number() ||
                    !command.value("pitch", nlohmann::json(0.0)).is_number())
                    return std::string("fields 'yaw' and 'pitch' must be numbers (radians)");
                app_.leaveLookThrough();
                app_.camera_.orbit(command.value("yaw", 0.0f), command.value("pitch", 0.0f));
                app_.sceneDirty_ = true;
                return std::nullopt;
            }
            if (op == "camera_from_view") {
                // {"op":"camera_from_view","name":N}: View > Camera from view.
                if (command.contains("name") && !command["name"].is_string())
                    return std::string("field 'name' must be a string");
                app_.cameraFromView(command.value("name", std::string("Camera")));
                return std::nullopt;
            }
            if (op == "quality") return quality(command);
            if (op == "close") {
                // As the window manager's close button: with unsaved changes the prompt opens and the
                // editor stays; otherwise the window closes and the script ends.
                app_.closeRequested_ = true;
                return std::nullopt;
            }
            if (op == "idle") {
                // {"op":"idle","frames":N}: N editor frames with no input, as the event loop runs them.
                const int n = command.value("frames", 1);
                if (n < 0 || n > 100000) return std::string("idle: 'frames' must be 0..100000");
                for (int i = 0; i < n; ++i) afterCommand();
                return std::nullopt;
            }
            if (op == "stats") {
                // {"op":"stats","path":F}: the counters of the statistics panel as JSON.
                std::string p = outputPath();
                const render::RenderCounts c = app_.renderer_.counts();
                nlohmann::json j = {{"redraws", app_.redraws_},
                                    {"framesRendered", c.framesRendered},
                                    {"frameBytesUploaded", c.frameBytesUploaded},
                                    {"bytesUploaded", c.uploads.bytesUploaded},
                                    {"controlRangeUploads", c.uploads.controlRangeUploads},
                                    {"recoveryOffered", app_.recovery_.path()},
                                    {"scenePath", app_.path_},
                                    {"modified", app_.modified()},
                                    {"recentFiles", app_.recent_.files()},
                                    {"recoveryFile", app_.recovery_.ownPath()}};
                // What the window shows and holds, for workflow tests that drive it with real events.
                nlohmann::json selection = nlohmann::json::array(), marks = nlohmann::json::array();
                for (int n : app_.editor_.selection())
                    selection.push_back(app_.scene_.nodes[static_cast<size_t>(n)].name);
                for (const auto& b : app_.scene_.viewBookmarks) marks.push_back(b.name);
                const OrbitCamera& view = app_.camera_;
                j["selection"] = selection;
                j["undoSteps"] = app_.editor_.history().undoCount();
                j["undoLabel"] = app_.editor_.history().undoLabel();
                j["leftPanelWidth"] = app_.leftW_;
                j["shading"] = EditorApp::shadingName(app_.shading_);
                j["autoKey"] = app_.editor_.autoKey;
                j["unkeyedPaint"] = app_.editor_.unkeyedPaint().size();
                j["bookmarks"] = marks;
                j["camera"] = {{"target", {view.target.x, view.target.y, view.target.z}},
                               {"distance", view.distance},
                               {"yaw", view.yaw},
                               {"pitch", view.pitch}};
                j["orthographic"] = app_.camera_.orthographic;
                j["lookThrough"] = app_.lookThrough_;
                j["lookThroughName"] = app_.lookThrough_ >= 0 && static_cast<size_t>(app_.lookThrough_) <
                                                                     app_.scene_.nodes.size()
                                           ? app_.scene_.nodes[static_cast<size_t>(app_.lookThrough_)].name
                                           : std::string();
                j["fileDialog"] = app_.browser_.isOpen() ? app_.browser_.folder() : std::string();
                j["brush"] = app_.brushPanel_.active();
                j["renderDialog"] = app_.showRender_;
                {
                    RenderRequest r = app_.renderRequest_;
                    app_.setRenderCamera(r);
                    j["renderCamera"] = app_.renderCameraLabel(r);
                }
                j["renderOutput"] = std::string(app_.renderPath_);
                j["widgets"] = ui::itemNames();
                for (const std::string& w : ui::itemNames())
                    if (auto r = ui::itemRect(w))
                        j["widgetRects"][w] = {r->min.x, r->min.y, r->max.x, r->max.y};
                j["pointer"] = {app_.pointerX_, app_.pointerY_};
                const ImVec2 mouse = ImGui::GetIO().MousePos;
                j["imguiMouse"] = {mouse.x, mouse.y};
                j["frame"] = std::lround(app_.scene_.timeline.time * app_.scene_.timeline.fps);
                std::ofstream out(p);
                out << j.dump(2) << "\n";
                if (!out) return "stats: cannot write '" + p + "'";
                return std::nullopt;
            }
            if (op == "pointer") return pointer(command);
            if (op == "input") return input(command);
            if (op == "tool") return tool(command);
            if (op == "drag") return drag(command);
            if (op == "slide") return slide(command);
            if (op == "quit") {
                app_.quit_ = true;
                return std::nullopt;
            }
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return "unknown command '" + quoteExcerpt(op) + "'";
    }
    std::optional<ViewCamera> viewCamera() override {
        return app_.viewCamera(std::max(app_.viewportW_, 1), std::max(app_.viewportH_, 1));
    }
    bool finished() override { return app_.quit_; }
    void afterCommand() override {
        // Each command shows in the real window, as if the user had done it; work in the background (a
        // render from the GUI) takes its step, as between two frames of the interactive loop.
        app_.stepRender();
        glfwPollEvents();
        app_.frame();
        app_.window_.swapBuffers();
    }

  private:
    // {"op":"screenshot","path":P,"region":"image"|"viewport"|"window"}: the presented image (with the
    // editor's overlays), the viewport's pixels as the window shows them, or the whole window.
    std::string scriptDir() const { return absoluteDir(app_.options_.script); }

    // A file the script reads: inside its folder, the shipped data or a folder given with --asset-path.
    std::string readablePath(const std::string& p) const {
        ConfinedPath c = confinePath(p, scriptDir(), "the script's folder");
        if (!c.ok()) throw std::runtime_error(c.reason);
        return c.path;
    }

    // A file the script writes: inside its folder or the --script-output folder, nowhere else.
    std::string writablePath(const std::string& p) const {
        const std::string resolved = resolvePath(p, scriptDir());
        const std::string& extra = app_.options_.scriptOutput;
        if (insideFolder(resolved, scriptDir()) || (!extra.empty() && insideFolder(resolved, extra)))
            return resolved;
        throw std::runtime_error(
            "'" + quoteExcerpt(p) + "' resolves to " + resolved + ", outside the script's folder " +
            scriptDir() + (extra.empty() ? "" : " and --script-output " + extra) +
            "; a script writes only there (give another folder with --script-output DIR)");
    }

    EditError screenshot(const std::string& p, const std::string& region) {
        if (region != "image" && region != "viewport" && region != "window")
            return "field 'region': '" + region + "' is not image, viewport or window";
        app_.sceneDirty_ = true;
        if (region == "image") {
            app_.renderSceneIfNeeded(app_.viewportW_, app_.viewportH_);
            writeImage(p, app_.renderer_.readPresented());
            return std::nullopt;
        }
        glfwPollEvents();
        app_.frame(); // renders the scene and draws the window into the back buffer
        writeImage(p, app_.windowImage(region == "viewport"));
        return std::nullopt;
    }

    // {"op":"look","node":NAME}: View > Look through that camera node; "" = the editor camera.
    EditError look(const nlohmann::json& command) {
        if (!command.contains("node") || !command["node"].is_string())
            return std::string(
                "missing string field 'node' (a camera node's name, or \"\" for the editor camera)");
        const std::string name = command["node"].get<std::string>();
        if (name.empty()) {
            app_.leaveLookThrough();
            app_.sceneDirty_ = true;
            return std::nullopt;
        }
        const auto& nodes = app_.scene_.nodes;
        for (size_t n = 0; n < nodes.size(); ++n)
            if (nodes[n].name == name) {
                if (nodes[n].camera < 0) return "node '" + name + "' has no camera";
                app_.setLookThrough(static_cast<int>(n));
                return std::nullopt;
            }
        return "no node named '" + name + "'";
    }

    // {"op":"quality","level":NAME}: View > Quality; "scene" = the scene's settings.
    EditError quality(const nlohmann::json& command) {
        if (!command.contains("level") || !command["level"].is_string())
            return std::string("missing string field 'level' (a measured level, or \"scene\")");
        const std::string level = command["level"].get<std::string>();
        if (level == "scene") return app_.chooseQuality(nullptr);
        app_.loadQualityLevelsForStyle();
        if (!app_.qualityLevels_)
            return "no measured levels for style '" + app_.scene_.stylization.style + "'" +
                   (app_.qualityError_.empty() ? "" : ": " + app_.qualityError_);
        const QualityLevel* l = app_.qualityLevels_->find(level);
        if (!l) return "field 'level': " + app_.qualityFile_ + " has no level '" + level + "'";
        return app_.chooseQuality(l);
    }

    // {"op":"render","path":"shot.####.png","size":[w,h],"frames":"A-B[:STEP]","aovs":[...],"target":T,
    //  "camera":NODE,"background":false}: File > Render's job (frames: the current one when absent; the
    //  camera: the viewport's when absent). Unless in the
    // background, the UI runs frame by frame until the render is over, as it does for the artist.
    EditError render(const nlohmann::json& command, const std::string& output) {
        RenderRequest r;
        r.output = output;
        if (command.contains("size")) {
            const auto& sz = command["size"];
            if (!sz.is_array() || sz.size() != 2 || !sz[0].is_number_integer() || !sz[1].is_number_integer())
                return std::string("field 'size' must be [width, height] in whole pixels");
            r.width = sz[0].get<int>(), r.height = sz[1].get<int>();
        }
        if (command.contains("frames")) {
            if (!command["frames"].is_string())
                return std::string("field 'frames' must be \"A-B[:STEP]\" or \"N\"");
            const FrameRange range = parseFrameRange(command["frames"].get<std::string>());
            r.first = range.first, r.last = range.last, r.step = range.step;
        } else {
            const Timeline& t = app_.scene_.timeline;
            r.first = r.last = static_cast<int>(std::lround(t.time * t.fps));
        }
        if (command.contains("aovs")) {
            if (!command["aovs"].is_array())
                return std::string("field 'aovs' must be an array of target names");
            for (const auto& a : command["aovs"]) {
                if (!a.is_string()) return std::string("field 'aovs' must be an array of target names");
                r.aovs.push_back(a.get<std::string>());
            }
        }
        r.target = command.value("target", r.target);
        // The camera: "camera" names a scene camera node; without it, the viewport's (as F12).
        const int chosen = app_.renderCamera_;
        if (command.contains("camera")) {
            if (!command["camera"].is_string())
                return std::string("field 'camera' must be a camera node's name");
            const std::string name = command["camera"].get<std::string>();
            int found = -1;
            for (size_t n = 0; n < app_.scene_.nodes.size(); ++n)
                if (app_.scene_.nodes[n].name == name && app_.scene_.nodes[n].camera >= 0)
                    found = static_cast<int>(n);
            if (found < 0) return "field 'camera': no camera node named '" + name + "'";
            app_.renderCamera_ = found, app_.renderCameraIndex_ = -1;
        } else {
            app_.renderCamera_ = -1;
        }
        app_.setRenderCamera(r);
        app_.renderCamera_ = chosen, app_.renderCameraIndex_ = -1;
        if (auto err = app_.startRender(r)) return err;
        if (command.value("background", false)) return std::nullopt;
        return waitRender();
    }

    EditError waitRender() {
        while (app_.renderJob_) afterCommand(); // a step, then a frame showing the progress dialog
        if (app_.renderFailed_) return app_.renderResult_;
        return std::nullopt;
    }

    // Raw pointer events with the brush tool on, queued as the GLFW callbacks queue them and consumed by the
    // next frame:
    // {"op":"pointer","events":[["press",u,v],["move",u,v],["release",u,v]]}, u v in the viewport (0..1;
    // -1..2 reaches past its edges).
    EditError pointer(const nlohmann::json& command) {
        if (!command.contains("events") || !command["events"].is_array() || command["events"].empty())
            return std::string("field 'events' must be a non-empty array of [kind, u, v]");
        std::vector<EditorApp::RawPointer> events;
        for (const auto& e : command["events"]) {
            if (!e.is_array() || e.size() != 3 || !e[0].is_string() || !e[1].is_number() || !e[2].is_number())
                return std::string("each event must be [\"press\"|\"move\"|\"release\", u, v]");
            const std::string kind = e[0].get<std::string>();
            PointerEvent::Kind k = PointerEvent::Kind::Move;
            if (kind == "press")
                k = PointerEvent::Kind::Press;
            else if (kind == "release")
                k = PointerEvent::Kind::Release;
            else if (kind != "move")
                return "unknown pointer event '" + kind + "' (press, move or release)";
            const double u = e[1].get<double>(), v = e[2].get<double>();
            if (!std::isfinite(u) || !std::isfinite(v)) return std::string("an event position is not finite");
            if (auto err = checkViewPoint(u, v, events.size() + 1)) return err;
            events.push_back({k, app_.viewportOrigin_.x + u * app_.viewportSize_.x,
                              app_.viewportOrigin_.y + v * app_.viewportSize_.y});
        }
        if (!app_.brushPanel_.active())
            app_.brushPanel_.toggle(); // pointer events paint with the brush tool (B)
        // Real events through the X server, as a mouse makes them: the pointer goes to the first position
        // (one frame, so the viewport knows it is hovered), then every press, motion and release.
        std::vector<SyntheticEvent> real;
        for (const auto& e : events) {
            real.push_back(moveTo(e.x, e.y));
            if (e.kind != PointerEvent::Kind::Move)
                real.push_back(button(1, e.kind == PointerEvent::Kind::Press));
        }
        return postAfterHover(real);
    }

    static SyntheticEvent moveTo(double x, double y) {
        SyntheticEvent e;
        e.kind = SyntheticEvent::Kind::Move, e.x = x, e.y = y;
        return e;
    }
    static SyntheticEvent button(int b, bool down) {
        SyntheticEvent e;
        e.kind = SyntheticEvent::Kind::Button, e.button = b, e.down = down;
        return e;
    }
    static SyntheticEvent key(const std::string& name, bool down) {
        SyntheticEvent e;
        e.kind = SyntheticEvent::Kind::Key, e.key = name, e.down = down;
        return e;
    }

    // The window takes the input focus (another window on the display may hold it), as a window does when
    // the artist clicks into it; then the events go to the X server.
    EditError postReal(const std::vector<SyntheticEvent>& events) {
        glfwFocusWindow(app_.window_.window());
        glfwPollEvents();
        return postEvents(app_.window_.window(), events);
    }

    // Moves the pointer to the first event's position and runs a frame there, then posts the rest: the next
    // frame takes them all (one frame's input, in order).
    EditError postAfterHover(const std::vector<SyntheticEvent>& events) {
        if (events.empty()) return std::nullopt;
        if (auto err = postReal({events.front()})) return err;
        afterCommand();
        app_.pointerQueue_.clear();
        return postReal(std::vector<SyntheticEvent>(events.begin() + 1, events.end()));
    }

    // Where an input event's "move" goes: [u, v] in the viewport (0..1), or the name of a widget drawn in the
    // last frame (ui/item_rects.h) for its centre, or {"widget":NAME,"dx":px,"dy":px} for a point offset
    // from its centre (or "edge":"right" for a point on its right edge).
    std::variant<glm::dvec2, std::string> eventPosition(const nlohmann::json& at, size_t n) {
        if (at.is_array() && at.size() == 2 && at[0].is_number() && at[1].is_number()) {
            const double u = at[0].get<double>(), v = at[1].get<double>();
            if (auto err = checkViewPoint(u, v, n)) return *err;
            return glm::dvec2(app_.viewportOrigin_.x + u * app_.viewportSize_.x,
                              app_.viewportOrigin_.y + v * app_.viewportSize_.y);
        }
        std::string name;
        double dx = 0.0, dy = 0.0;
        bool rightEdge = false;
        if (at.is_string()) {
            name = at.get<std::string>();
        } else if (at.is_object() && at.contains("widget") && at["widget"].is_string()) {
            name = at["widget"].get<std::string>();
            dx = at.value("dx", 0.0), dy = at.value("dy", 0.0);
            rightEdge = at.value("edge", std::string()) == "right";
        } else {
            return "event " + std::to_string(n) +
                   ": 'move' must be [u, v], a widget name or {\"widget\":NAME}";
        }
        auto r = ui::itemRect(name);
        if (!r) {
            std::string names;
            for (const auto& k : ui::itemNames()) names += (names.empty() ? "" : ", ") + k;
            return "event " + std::to_string(n) + ": no widget '" + name +
                   "' in the window (there are: " + names + ")";
        }
        const ImVec2 c = r->centre();
        return glm::dvec2((rightEdge ? r->max.x - 1.0 : c.x) + dx, c.y + dy);
    }

    // {"op":"input","events":[...],"frame_ms":MS}: real mouse and keyboard events through the X server, in
    // order. Each event is one of {"move":AT} (AT: [u, v] in the viewport, a widget name, or
    // {"widget":NAME,"dx":..,"dy":..,"edge":"right"}), {"press":B}, {"release":B}, {"click":B} (B: "left",
    // "middle", "right"), {"scroll":N} (wheel notches, + away from the user), {"key":K} (a tap),
    // {"key_down":K}, {"key_up":K} (K: an X keysym name: "Return", "Shift_L", "Control_L", "F12", "w"),
    // {"wait":MS} and {"frames":N} (N editor frames run between events). A click and a key tap take a frame
    // between press and release, as a hand does. With "frame_ms" every frame takes at least MS
    // milliseconds (a loaded machine) and the events arrive from another connection while frames run, as
    // a hand goes on moving during a slow frame; "frames" cannot be used then.
    EditError input(const nlohmann::json& command) {
        if (!command.contains("events") || !command["events"].is_array() || command["events"].empty())
            return std::string("field 'events' must be a non-empty array");
        const int frameMs = command.value("frame_ms", 0);
        if (frameMs < 0 || frameMs > 10000) return std::string("field 'frame_ms' must be 0..10000");
        static const std::map<std::string, int> buttons = {{"left", 1}, {"middle", 2}, {"right", 3}};
        size_t n = 0; // the event being read
        // Chunks of events separated by frames to run. A move's position is found when its chunk is posted,
        // from the frame just drawn (a widget may have moved since the script started).
        struct Pending {
            SyntheticEvent event;
            nlohmann::json at; // a move's target
            size_t index = 0;
        };
        std::vector<std::pair<std::vector<Pending>, int>> chunks(1);
        auto add = [&](SyntheticEvent e, nlohmann::json at = nullptr) {
            chunks.back().first.push_back({std::move(e), std::move(at), n});
        };
        auto resolve = [&](const std::vector<Pending>& pending,
                           std::vector<SyntheticEvent>& out) -> EditError {
            for (const Pending& p : pending) {
                SyntheticEvent e = p.event;
                if (!p.at.is_null()) {
                    auto pos = eventPosition(p.at, p.index);
                    if (auto* err = std::get_if<std::string>(&pos)) return *err;
                    e.x = std::get<glm::dvec2>(pos).x, e.y = std::get<glm::dvec2>(pos).y;
                }
                out.push_back(e);
            }
            return std::nullopt;
        };
        auto frames = [&](int count) { chunks.back().second += count, chunks.emplace_back(); };
        for (const auto& e : command["events"]) {
            ++n;
            const std::string where = "event " + std::to_string(n);
            if (!e.is_object() || e.size() != 1) return where + ": must be an object with one field";
            const std::string kind = e.begin().key();
            const nlohmann::json& v = e.begin().value();
            if (kind == "move") {
                if (auto p = eventPosition(v, n);
                    std::holds_alternative<std::string>(p) && !v.is_string() && !v.is_object())
                    return std::get<std::string>(p); // malformed (a widget may appear later)
                add(moveTo(0.0, 0.0), v);
            } else if (kind == "press" || kind == "release" || kind == "click") {
                const std::string b = v.is_string() ? v.get<std::string>() : std::string();
                auto it = buttons.find(b);
                if (it == buttons.end()) return where + ": button '" + b + "' is not left, middle or right";
                if (kind == "click") {
                    add(button(it->second, true));
                    if (frameMs == 0) frames(1);
                    add(button(it->second, false));
                } else {
                    add(button(it->second, kind == "press"));
                }
            } else if (kind == "scroll") {
                if (!v.is_number_integer() || std::abs(v.get<int>()) > 100)
                    return where + ": 'scroll' must be a whole number of notches, -100..100";
                for (int i = 0; i < std::abs(v.get<int>()); ++i) {
                    add(button(v.get<int>() > 0 ? 4 : 5, true));
                    add(button(v.get<int>() > 0 ? 4 : 5, false));
                }
            } else if (kind == "key" || kind == "key_down" || kind == "key_up") {
                if (!v.is_string() || v.get<std::string>().empty()) return where + ": the key must be a name";
                if (kind != "key_up") add(key(v.get<std::string>(), true));
                if (kind == "key" && frameMs == 0) frames(1);
                if (kind != "key_down") add(key(v.get<std::string>(), false));
            } else if (kind == "wait") {
                if (!v.is_number_integer() || v.get<int>() < 0 || v.get<int>() > 10000)
                    return where + ": 'wait' must be 0..10000 milliseconds";
                SyntheticEvent w;
                w.kind = SyntheticEvent::Kind::Wait, w.waitMs = v.get<int>();
                add(w);
            } else if (kind == "frames") {
                if (frameMs > 0) return where + ": 'frames' cannot be used with 'frame_ms'";
                if (!v.is_number_integer() || v.get<int>() < 0 || v.get<int>() > 1000)
                    return where + ": 'frames' must be 0..1000";
                frames(v.get<int>());
            } else {
                return where + ": unknown event '" + kind +
                       "' (move, press, release, click, scroll, key, key_down, key_up, wait, frames)";
            }
        }
        afterCommand(); // the layout the positions are found in is the one on screen
        if (frameMs == 0) {
            for (const auto& [pending, after] : chunks) {
                std::vector<SyntheticEvent> events;
                if (auto err = resolve(pending, events)) return err;
                if (auto err = postReal(events)) return err;
                for (int i = 0; i < after; ++i) afterCommand();
            }
            return std::nullopt; // the script runner's frame after the command takes the last events
        }
        std::vector<SyntheticEvent> all;
        for (const auto& c : chunks)
            if (auto err = resolve(c.first, all)) return err;
        glfwFocusWindow(app_.window_.window());
        glfwPollEvents();
        EventPoster poster(app_.window_.window(), std::move(all));
        const auto slowFrame = [&] {
            const auto start = Clock::now();
            afterCommand();
            std::this_thread::sleep_until(start + std::chrono::milliseconds(frameMs));
        };
        while (!poster.done()) slowFrame();
        auto err = poster.join();
        XSyncWindowDisplay();
        slowFrame(); // the events that arrived during the last frame
        return err;
    }

    void XSyncWindowDisplay() {
        // What the poster's connection sent is handled by the server; a round trip on the window's own
        // connection brings the resulting events into its queue.
        postEvents(app_.window_.window(), {});
    }

    // {"op":"tool","tool":"select"|"move"|"rotate"|"scale"}: as Q / W / E / R.
    EditError tool(const nlohmann::json& command) {
        const std::string t = command.value("tool", std::string());
        static const std::pair<const char*, GizmoMode> modes[] = {{"select", GizmoMode::Select},
                                                                  {"move", GizmoMode::Move},
                                                                  {"rotate", GizmoMode::Rotate},
                                                                  {"scale", GizmoMode::Scale}};
        for (const auto& [name, mode] : modes)
            if (t == name) {
                app_.setTool(mode);
                return std::nullopt;
            }
        return "field 'tool': '" + t + "' is not select, move, rotate or scale";
    }

    // {"op":"drag","handle":"x"|"y"|"z"|"centre","pixels":[dx,dy]}: the mouse presses on the handle where
    // the artist would (a point the handle picks), moves by `pixels` in four steps and releases, as raw
    // window events consumed by the next frame.
    EditError drag(const nlohmann::json& command) {
        const std::string h = command.value("handle", std::string());
        GizmoHandle handle = h == "x"        ? GizmoHandle::X
                             : h == "y"      ? GizmoHandle::Y
                             : h == "z"      ? GizmoHandle::Z
                             : h == "centre" ? GizmoHandle::Centre
                                             : GizmoHandle::None;
        if (handle == GizmoHandle::None) return "field 'handle': '" + h + "' is not x, y, z or centre";
        const auto& px = command.contains("pixels") ? command["pixels"] : nlohmann::json();
        if (!px.is_array() || px.size() != 2 || !px[0].is_number() || !px[1].is_number())
            return std::string("field 'pixels' must be [dx, dy]");
        const glm::vec2 by(px[0].get<float>(), px[1].get<float>());
        if (!std::isfinite(by.x) || !std::isfinite(by.y)) return std::string("field 'pixels' is not finite");
        const std::vector<int> node = app_.gizmo_.targetNodes(app_.editor_);
        if (node.empty())
            return std::string("no handles: pick move, rotate or scale and select a node first");
        const ImVec2 size = app_.viewportSize_;
        const ViewCamera cam = app_.viewCamera(static_cast<int>(size.x), static_cast<int>(size.y));
        auto g = app_.gizmo_.geometry(app_.scene_, node, cam);
        if (!g) return std::string("the selected node is behind the camera");
        // Candidate press points along the handle (or around its ring); the first the handle picks.
        std::vector<glm::vec3> candidates;
        if (handle == GizmoHandle::Centre) {
            candidates.push_back(g->origin);
        } else {
            const glm::vec3 a = g->axes[static_cast<int>(handle) - static_cast<int>(GizmoHandle::X)];
            glm::vec3 u = std::abs(a.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            glm::vec3 e1 = glm::normalize(glm::cross(a, u)), e2 = glm::cross(a, e1);
            for (int k = 0; k < 64; ++k) {
                float t = static_cast<float>(k) / 64.0f;
                if (app_.gizmo_.mode == GizmoMode::Rotate)
                    candidates.push_back(g->origin + g->length * (std::cos(6.2831853f * t) * e1 +
                                                                  std::sin(6.2831853f * t) * e2));
                else
                    candidates.push_back(g->origin + g->length * (0.95f - 0.5f * t) * a);
            }
        }
        std::optional<glm::vec2> press;
        for (const glm::vec3& c : candidates) {
            auto q = cam.project(c);
            if (q && app_.gizmo_.hit(app_.scene_, node, cam, glm::vec2(*q)) == handle) {
                press = glm::vec2(*q);
                break;
            }
        }
        if (!press) return "handle '" + h + "' cannot be picked in this view";
        const glm::vec2 origin(app_.viewportOrigin_.x, app_.viewportOrigin_.y), extent(size.x, size.y);
        const glm::vec2 start = origin + *press * extent;
        std::vector<SyntheticEvent> real = {moveTo(start.x, start.y), button(1, true)};
        for (int k = 1; k <= 4; ++k) {
            glm::vec2 p = start + by * (static_cast<float>(k) / 4.0f);
            real.push_back(moveTo(p.x, p.y));
        }
        real.push_back(button(1, false));
        return postAfterHover(real);
    }

    // {"op":"slide","param":NAME,"values":[v, ...]}: a style (or framework) parameter's slider dragged
    // through the values, one editor frame each, and released at the last, through the code the panel runs;
    // with "material":NAME|INDEX the material attribute of that name. {"op":"slide","transform":
    // "translation"|"scale","values":[[x,y,z], ...]}: the Attributes panel's field of the one selected node.
    EditError slide(const nlohmann::json& command) {
        const nlohmann::json values = command.value("values", nlohmann::json());
        if (!values.is_array() || values.empty())
            return std::string("field 'values' must be a non-empty array");
        if (command.contains("transform")) {
            const std::string field = command.value("transform", std::string());
            if (field != "translation" && field != "scale")
                return "field 'transform': '" + field + "' is not translation or scale";
            if (app_.editor_.selection().size() != 1)
                return std::string("slide a transform: select one node");
            const int node = app_.editor_.selection().front();
            for (size_t i = 0; i < values.size(); ++i) {
                const auto& v = values[i];
                if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
                    !v[2].is_number())
                    return std::string("each value must be [x, y, z]");
                Transform t = app_.scene_.nodes[static_cast<size_t>(node)].transform;
                (field == "translation" ? t.translation : t.scale) =
                    glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
                app_.editTransform(node, t, i + 1 == values.size());
                afterCommand();
            }
            return std::nullopt;
        }
        const std::string name = command.value("param", std::string());
        if (name.empty()) return std::string("missing field 'param' (or 'transform')");
        int material = -1;
        if (command.contains("material")) {
            const auto& m = command["material"];
            for (size_t i = 0; i < app_.scene_.materials.size(); ++i)
                if ((m.is_string() && app_.scene_.materials[i].name == m.get<std::string>()) ||
                    (m.is_number_integer() && m.get<int>() == static_cast<int>(i)))
                    material = static_cast<int>(i);
            if (material < 0) return "no material " + m.dump();
        }
        for (size_t i = 0; i < values.size(); ++i) {
            if (!values[i].is_number()) return std::string("each value must be a number");
            const ui::ParamEdit e{name, values[i].get<double>(), i + 1 == values.size()};
            material < 0 ? app_.editStyleParam(e) : app_.editMaterialParam(material, e);
            afterCommand();
        }
        return std::nullopt;
    }

    EditorApp& app_;
};

int EditorApp::runScript() {
    AppScriptHost host(*this);
    ScriptRunner runner(editor_, &host);
    ScriptResult r = runner.runFile(options_.script);
    for (const auto& w : r.warnings) std::fprintf(stderr, "easel: warning: %s\n", boundedLine(w).c_str());
    if (!r.ok) {
        std::fprintf(stderr, "easel: %s\n", boundedLine(r.error).c_str());
        return 1;
    }
    return 0;
}

} // namespace easel::app
