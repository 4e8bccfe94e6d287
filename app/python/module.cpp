// easel._easel: the native part of the Python module `easel` (docs/python.md). Scenes come from the model
// (core/), edits go through its Editor, rendering is `easel render`'s own code (app/headless.h,
// app/sequence.h) on a headless EGL context, scripts run through core/edit/script.h, and main() is the
// command line's option parser and commands.
#include "easel_py.h"

#include "aov.h"
#include "bench_ladder.h"
#include "command_line.h"
#include "delivery.h"
#include "docs_command.h"
#include "edit/script.h"
#include "farm.h"
#include "gpu/context.h"
#include "headless.h"
#include "io/files.h"
#include "io/image.h"
#include "io/scene_io.h"
#include "options.h"
#include "render_job.h"
#include "scene/keyframes.h"
#include "scene/message.h"
#include "scene_source.h"
#include "sequence.h"
#include "style/style.h"

#include <nlohmann/json.hpp>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace easel::py {

// ---- errors ------------------------------------------------------------------------------------------

namespace {

// An exception of easel._errors to raise once the C++ stack has unwound.
struct Raise {
    PyObject* type;
    std::string message;
};

struct ErrorTypes {
    PyObject *error = nullptr, *unknownName = nullptr, *wrongType = nullptr, *badValue = nullptr;
    PyObject *warning = nullptr, *clampWarning = nullptr;
};

ErrorTypes& errorTypes() {
    static ErrorTypes t;
    return t;
}

} // namespace

void fail(const std::string& message) {
    throw Raise{errorTypes().error, boundedLine(message)};
}
void failName(const std::string& message) {
    throw Raise{errorTypes().unknownName, boundedLine(message)};
}
void failType(const std::string& message) {
    throw Raise{errorTypes().wrongType, boundedLine(message)};
}
void failValue(const std::string& message) {
    throw Raise{errorTypes().badValue, boundedLine(message)};
}

void warn(const std::string& message, bool clamped) {
    PyObject* type = clamped ? errorTypes().clampWarning : errorTypes().warning;
    if (PyErr_WarnEx(type, boundedLine(message).c_str(), 1) != 0) throw pyb::error_already_set();
}

void check(const EditError& e) {
    if (e) fail(*e);
}

// ---- declared values ---------------------------------------------------------------------------------

ParamValue toParamValue(const ParamDecl& decl, const pyb::handle& value) {
    PyObject* v = value.ptr();
    if (PyBool_Check(v)) return value.cast<bool>();
    const std::string type = pyb::str(pyb::type::handle_of(value).attr("__name__"));
    if (type == "bool_") return value.cast<bool>(); // numpy.bool_
    if (PyUnicode_Check(v)) return value.cast<std::string>();
    if (PyNumber_Check(v) && !PySequence_Check(v)) {
        const double d = PyFloat_AsDouble(v);
        if (!(d == -1.0 && PyErr_Occurred())) return d;
        PyErr_Clear();
    }
    if (decl.type == ParamType::Color && PySequence_Check(v)) {
        try {
            auto c = value.cast<std::vector<double>>();
            if (c.size() == 3)
                return glm::vec3(static_cast<float>(c[0]), static_cast<float>(c[1]),
                                 static_cast<float>(c[2]));
        } catch (const pyb::cast_error&) {
        }
    }
    failType("parameter '" + decl.name + "' cannot take a " + type + " value");
}

pyb::object fromParamValue(const ParamDecl& decl, const ParamValue& value) {
    if (const double* x = std::get_if<double>(&value)) {
        if (decl.type == ParamType::Int) return pyb::int_(static_cast<long long>(std::llround(*x)));
        return pyb::float_(*x);
    }
    if (const bool* b = std::get_if<bool>(&value)) return pyb::bool_(*b);
    if (const glm::vec3* c = std::get_if<glm::vec3>(&value)) return pyb::make_tuple(c->x, c->y, c->z);
    return pyb::str(std::get<std::string>(value));
}

void checkParamValue(const ParamDecl& decl, ParamValue value) {
    bool clamped = false;
    if (auto e = validateParam(decl, value, clamped)) {
        if (e->find("' expects ") != std::string::npos) failType(*e);
        failValue(*e);
    }
}

pyb::dict paramInfo(const ParamDecl& d) {
    static const char* types[] = {"float", "int", "bool", "color", "enum", "string"};
    pyb::dict out;
    out["name"] = d.name;
    out["label"] = d.label;
    out["type"] = types[static_cast<int>(d.type)];
    out["default"] = fromParamValue(d, d.defaultValue);
    const bool number = d.type == ParamType::Float || d.type == ParamType::Int || d.type == ParamType::Color;
    out["min"] = number ? pyb::cast(d.hardMin) : pyb::none();
    out["max"] = number ? pyb::cast(d.hardMax) : pyb::none();
    out["soft_min"] = number ? pyb::cast(d.softMin) : pyb::none();
    out["soft_max"] = number ? pyb::cast(d.softMax) : pyb::none();
    out["unit"] = d.unit;
    out["options"] = d.options;
    out["group"] = d.group;
    out["description"] = d.description;
    out["scales_with_render_scale"] = d.scalesWithRenderScale;
    return out;
}

// ---- lookups -----------------------------------------------------------------------------------------

int findNode(const Scene& scene, const std::string& name) {
    for (size_t i = 0; i < scene.nodes.size(); ++i)
        if (scene.nodes[i].name == name) return static_cast<int>(i);
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        const int m = scene.nodes[i].mesh;
        if (m >= 0 && static_cast<size_t>(m) < scene.meshes.size() &&
            scene.meshes[static_cast<size_t>(m)].name == name)
            return static_cast<int>(i);
    }
    failName("no node or mesh named '" + name + "'");
}

int findMaterial(const Scene& scene, const pyb::handle& which) {
    if (PyLong_Check(which.ptr())) {
        const long long i = which.cast<long long>();
        if (i < 0 || static_cast<size_t>(i) >= scene.materials.size())
            failName("no material " + std::to_string(i));
        return static_cast<int>(i);
    }
    if (!PyUnicode_Check(which.ptr())) failType("a material is given by its index or its name");
    const std::string name = which.cast<std::string>();
    for (size_t i = 0; i < scene.materials.size(); ++i)
        if (scene.materials[i].name == name) return static_cast<int>(i);
    failName("no material named '" + name + "'");
}

ControlChannel parseChannel(const std::string& name) {
    auto c = parseControlChannel(name);
    if (!c) failName("unknown channel '" + name + "' (expected e.g. \"pigment.density\")");
    return *c;
}

std::string knownStyles() {
    std::string names;
    for (const auto& s : styleDecls()) names += (names.empty() ? "" : ", ") + s.name;
    return names;
}

namespace {

// ---- the GPU: one headless context and shader library per process --------------------------------------

struct Gpu {
    std::unique_ptr<gpu::Context> context;
    std::unique_ptr<gpu::ShaderLibrary> shaders;
};

Gpu& gpuState() {
    static Gpu* g = new Gpu; // never destroyed by C++: shutdown() releases it while the process still can
    return *g;
}

gpu::ShaderLibrary& shaders() {
    Gpu& g = gpuState();
    if (!g.context) {
        g.context = gpu::createHeadlessContext();
        g.shaders = std::make_unique<gpu::ShaderLibrary>(std::string(EASEL_SOURCE_DIR) + "/shaders");
    }
    g.context->makeCurrent();
    return *g.shaders;
}

void shutdown() {
    Gpu& g = gpuState();
    if (g.context) g.context->makeCurrent();
    g.shaders.reset();
    g.context.reset();
}

// ---- rendering -----------------------------------------------------------------------------------------

// What `easel render` would be given for these arguments (the same defaults: 960 x 540, target output,
// the measured quality level Final).
struct RenderArgs {
    std::pair<int, int> size{960, 540};
    std::vector<std::string> targets{"output"};
    std::string output;
    std::optional<double> scale;
    std::string quality;
    std::vector<std::string> aovs;
    bool allControls = false, bake = true;
    bool uint8 = false;
};

app::Options renderOptions(const PyScene& s, const RenderArgs& a) {
    app::Options o;
    o.command = app::Command::Render;
    o.scene = s.path;
    const auto [w, h] = a.size;
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
        failValue("size: expected (width, height) from 1 to 16384, got (" + std::to_string(w) + ", " +
                  std::to_string(h) + ")");
    if (static_cast<uint64_t>(w) * static_cast<uint64_t>(h) > app::kMaxRenderPixels)
        failValue("size: " + std::to_string(w) + "x" + std::to_string(h) + " is more than " +
                  std::to_string(app::kMaxRenderPixels) + " pixels (8192x8192, or 8K UHD at 7680x4320)");
    o.width = w, o.height = h;
    if (a.scale) {
        if (!(*a.scale >= 0.25 && *a.scale <= 2.0))
            failValue("scale: expected a number from 0.25 to 2, got " + std::to_string(*a.scale));
        o.scale = static_cast<float>(*a.scale);
    }
    if (!a.quality.empty() && a.quality != "Draft" && a.quality != "Preview" && a.quality != "Final" &&
        a.quality != "none")
        failValue("quality: expected Draft, Preview, Final or none, got '" + a.quality + "'");
    o.quality = a.quality;
    if (a.targets.empty()) failValue("targets: name at least one target");
    o.target = a.targets.front();
    o.output = a.output;
    o.aovs = a.aovs;
    o.allControls = a.allControls;
    o.noBake = !a.bake;
    o.progress = app::Progress::None;
    return o;
}

// Unknown targets raise UnknownNameError with the list the command line gives.
void checkTargets(const render::Renderer& renderer, const std::vector<std::string>& targets) {
    for (const auto& t : targets)
        if (!renderer.graph().has(t)) {
            try {
                app::checkTarget(renderer, t);
            } catch (const std::exception& e) {
                std::string m = e.what();
                if (m.rfind("--target: ", 0) == 0) m = m.substr(10);
                failName(m);
            }
        }
}

// A target as NumPy: (height, width, channels) float32 as read back; display targets as uint8 (the PNG
// writer's bytes) when asked.
pyb::array toArray(const Image& img, bool asBytes) {
    const std::vector<pyb::ssize_t> shape{img.height, img.width, img.channels};
    if (asBytes) {
        pyb::array_t<uint8_t> a(shape);
        uint8_t* out = a.mutable_data();
        for (size_t i = 0; i < img.pixels.size(); ++i) {
            const float p = img.pixels[i];
            out[i] =
                static_cast<uint8_t>(std::isfinite(p) ? std::clamp(p, 0.0f, 1.0f) * 255.0f + 0.5f : 0.0f);
        }
        return a;
    }
    pyb::array_t<float> a(shape);
    std::copy(img.pixels.begin(), img.pixels.end(), a.mutable_data());
    return a;
}

pyb::object collect(const render::Renderer& renderer, const RenderArgs& a, bool single) {
    pyb::dict out;
    for (const auto& t : a.targets) {
        const bool bytes = a.uint8 && app::isDisplayTarget(renderer.graph(), t);
        out[pyb::str(t)] = toArray(app::deliveredTarget(renderer, t), bytes);
    }
    if (single) return out[pyb::str(a.targets.front())];
    return out;
}

// A frame range as --frames takes it: a range (step >= 1), a frame number, or the text itself.
std::string frameSpec(const pyb::object& frames) {
    if (frames.is_none()) return "";
    if (pyb::isinstance<pyb::str>(frames)) return frames.cast<std::string>();
    if (PyLong_Check(frames.ptr())) return std::to_string(frames.cast<long long>());
    if (pyb::isinstance(frames, pyb::module_::import("builtins").attr("range"))) {
        const long long start = frames.attr("start").cast<long long>();
        const long long stop = frames.attr("stop").cast<long long>();
        const long long step = frames.attr("step").cast<long long>();
        if (step < 1) failValue("frames: a range needs a step of at least 1");
        if (stop <= start) failValue("frames: the range is empty");
        const long long last = start + (stop - 1 - start) / step * step;
        return std::to_string(start) + "-" + std::to_string(last) + ":" + std::to_string(step);
    }
    failType("frames must be a range, a frame number or \"A-B[:STEP]\"");
}

struct FrameHooks {
    pyb::object progress; // callable(frame, index, count, path, skipped, fps, elapsed, eta) or None
    std::function<void(int, const render::Renderer&)> rendered;
};

// The sequence through app::renderSequence on a copy of the scene; Ctrl+C (KeyboardInterrupt) and an
// exception in the progress callback stop it after a complete frame.
int runFrames(const PyScene& s, const app::Options& o, const FrameHooks& f,
              const std::vector<std::string>& keep) {
    gpu::ShaderLibrary& lib = shaders();
    Scene copy = *s.scene;
    render::Renderer renderer(lib);
    app::prepareRender(o, copy, renderer);
    app::SequenceHooks hooks;
    hooks.signals = false; // Python's own SIGINT handler raises KeyboardInterrupt through stop()
    hooks.keep = keep;
    hooks.rendered = f.rendered;
    if (!f.progress.is_none())
        hooks.progress = [&](const app::FrameProgress& p) {
            f.progress(p.frame, p.index, p.count, p.path, p.skipped, p.fps, p.elapsed,
                       std::isfinite(p.eta) ? pyb::cast(p.eta) : pyb::none());
        };
    hooks.stop = [] {
        if (PyErr_CheckSignals() != 0) throw pyb::error_already_set();
        return false;
    };
    // The scene as Python holds it (maybe edited since it was read): what the frames' fingerprint is of.
    if (!o.output.empty()) hooks.sceneDigest = app::sceneContentDigest(*s.scene);
    return app::renderSequence(o, copy, lib, renderer, hooks);
}

pyb::object render(const ScenePtr& s, const RenderArgs& a, const pyb::object& frame, bool single) {
    app::Options o = renderOptions(*s, a);
    if (!frame.is_none() || !a.aovs.empty()) {
        // A frame of the timeline (keys and animations evaluated there), or AOVs: `easel render --frames N`.
        if (frame.is_none()) {
            const Timeline& t = s->scene->timeline;
            o.frameSpec = std::to_string(keyFrame(t.time, t.fps > 0 ? t.fps : 24.0));
        } else {
            const double f = frame.cast<double>();
            if (f != std::floor(f) || std::abs(f) > 1e7) failValue("frame must be a whole frame number");
            o.frameSpec = std::to_string(static_cast<long long>(f));
        }
        pyb::object result;
        FrameHooks hooks{pyb::none(), [&](int, const render::Renderer& r) {
                             checkTargets(r, a.targets);
                             result = collect(r, a, single);
                         }};
        runFrames(*s, o, hooks, a.targets);
        return result;
    }
    // A still of the scene as it is: `easel render SCENE --output F`.
    gpu::ShaderLibrary& lib = shaders();
    Scene copy = *s->scene;
    render::Renderer renderer(lib);
    app::prepareRender(o, copy, renderer);
    // The still's code, with the targets checked as Python names them first.
    std::vector<Image> images;
    try {
        images = app::renderStill(o, copy, lib, renderer, a.targets);
    } catch (const std::runtime_error& e) {
        if (std::string(e.what()).rfind("--target: ", 0) == 0) checkTargets(renderer, a.targets);
        throw;
    }
    if (!o.output.empty()) app::writeStill(o, copy, renderer, app::sceneContentDigest(*s->scene));
    pyb::dict out;
    for (size_t i = 0; i < a.targets.size(); ++i)
        out[pyb::str(a.targets[i])] =
            toArray(images[i], a.uint8 && app::isDisplayTarget(renderer.graph(), a.targets[i]));
    if (single) return out[pyb::str(a.targets.front())];
    return out;
}

pyb::object renderSequence(const ScenePtr& s, const RenderArgs& a, const pyb::object& frames, bool single,
                           bool images, bool resume, const pyb::object& fps, const pyb::object& progress) {
    app::Options o = renderOptions(*s, a);
    o.frameSpec = frameSpec(frames);
    o.resume = resume;
    if (!fps.is_none()) {
        const double f = fps.cast<double>();
        if (!(f >= 0.001 && f <= 1000.0)) failValue("fps: expected a number from 0.001 to 1000");
        o.fps = f;
    }
    if (o.output.empty() && o.frameSpec.empty() &&
        s->scene->timeline.lastFrame < s->scene->timeline.firstFrame)
        fail("the scene's frame range is empty; give frames=");
    pyb::dict byFrame;
    std::vector<std::string> paths;
    FrameHooks hooks{progress, nullptr};
    if (images)
        hooks.rendered = [&](int f, const render::Renderer& r) {
            checkTargets(r, a.targets);
            byFrame[pyb::int_(f)] = collect(r, a, single);
        };
    pyb::object user = progress;
    pyb::cpp_function record([&](int frame, size_t index, size_t count, std::string path, bool skipped,
                                 double rate, double elapsed, pyb::object eta) {
        if (!path.empty()) paths.push_back(path);
        if (!user.is_none()) user(frame, index, count, path, skipped, rate, elapsed, eta);
    });
    hooks.progress = record;
    runFrames(*s, o, hooks, a.targets);
    if (images) return pyb::object(byFrame);
    return pyb::cast(paths);
}

// ---- scripts -------------------------------------------------------------------------------------------

// The ops of the application that a script can have without the editor window: open, save, render (File >
// Render's frames, written by the command line's code) and quit. Paths follow the editor's rules: relative
// to the script's folder; read inside it, the shipped data or --asset-path folders; written inside it or
// `script_output`.
class HeadlessScriptHost : public ScriptHost {
  public:
    HeadlessScriptHost(PyScene& s, std::string scriptDir, std::string output)
        : s_(s), dir_(std::move(scriptDir)), output_(std::move(output)) {}

    EditError appCommand(const std::string& op, const nlohmann::json& cmd) override {
        static const char* window[] = {"wait",    "cancel",  "thumbnails", "screenshot", "look",
                                       "quality", "pointer", "tool",       "drag",       "slide",
                                       "idle",    "stats",   "close"};
        for (const char* w : window)
            if (op == w)
                return "needs the editor window: run the script with easel --script under a display "
                       "(xvfb-run -a easel --script FILE)";
        try {
            if ((op == "open" || op == "render") && cmd.value("background", false))
                return std::string("background work needs the editor window (easel --script); drop "
                                   "\"background\" to run it here");
            if (op == "quit") return std::nullopt;
            if (op == "open") {
                Scene loaded = loadScene(readable(path(cmd)));
                *s_.scene = std::move(loaded);
                s_.editor->sceneReplaced();
                s_.editor->evaluateKeys();
                s_.path = readable(path(cmd));
                s_.savedRevision = s_.editor->history().stateId();
                return std::nullopt;
            }
            if (op == "save") {
                const std::string p = writable(path(cmd));
                saveScene(*s_.scene, p);
                s_.path = p;
                s_.savedRevision = s_.editor->history().stateId();
                return std::nullopt;
            }
            if (op == "render") return render(cmd, writable(path(cmd)));
        } catch (const pyb::error_already_set&) {
            throw;
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return "unknown command '" + quoteExcerpt(op) + "'";
    }

  private:
    static std::string path(const nlohmann::json& cmd) {
        if (!cmd.contains("path") || !cmd["path"].is_string())
            throw std::runtime_error("missing string field 'path'");
        return cmd["path"].get<std::string>();
    }
    std::string readable(const std::string& p) const {
        ConfinedPath c = confinePath(p, dir_, "the script's folder");
        if (!c.ok()) throw std::runtime_error(c.reason);
        return c.path;
    }
    std::string writable(const std::string& p) const {
        const std::string resolved = resolvePath(p, dir_);
        if (insideFolder(resolved, dir_) || (!output_.empty() && insideFolder(resolved, output_)))
            return resolved;
        throw std::runtime_error("'" + quoteExcerpt(p) + "' resolves to " + resolved +
                                 ", outside the script's folder " + dir_ +
                                 (output_.empty() ? "" : " and script_output " + output_) +
                                 "; a script writes only there (give another folder with script_output=)");
    }
    // {"op":"render","path":P,"size":[w,h],"frames":"A-B[:STEP]","aovs":[...],"target":T}: as the editor's
    // File > Render renders it (the frames of `easel render --frames`).
    EditError render(const nlohmann::json& cmd, const std::string& output) {
        app::RenderRequest r;
        r.output = output;
        if (cmd.contains("size")) {
            const auto& sz = cmd["size"];
            if (!sz.is_array() || sz.size() != 2 || !sz[0].is_number_integer() || !sz[1].is_number_integer())
                return std::string("field 'size' must be [width, height] in whole pixels");
            r.width = sz[0].get<int>(), r.height = sz[1].get<int>();
        }
        if (cmd.contains("frames")) {
            if (!cmd["frames"].is_string())
                return std::string("field 'frames' must be \"A-B[:STEP]\" or \"N\"");
            const app::FrameRange range = app::parseFrameRange(cmd["frames"].get<std::string>());
            r.first = range.first, r.last = range.last, r.step = range.step;
        } else {
            const Timeline& t = s_.scene->timeline;
            r.first = r.last = keyFrame(t.time, t.fps > 0 ? t.fps : 24.0);
        }
        if (cmd.contains("aovs")) {
            if (!cmd["aovs"].is_array()) return std::string("field 'aovs' must be an array of target names");
            for (const auto& a : cmd["aovs"]) {
                if (!a.is_string()) return std::string("field 'aovs' must be an array of target names");
                r.aovs.push_back(a.get<std::string>());
            }
        }
        if (cmd.contains("target")) {
            if (!cmd["target"].is_string()) return std::string("field 'target' must be a target name");
            r.target = cmd["target"].get<std::string>();
        }
        if (auto e = app::checkRenderRequest(r)) return e;
        app::Options o = app::renderOptions(r);
        o.scene = s_.path;
        o.progress = app::Progress::None;
        runFrames(s_, o, FrameHooks{pyb::none(), nullptr}, {});
        return std::nullopt;
    }

    PyScene& s_;
    std::string dir_, output_;
};

pyb::dict runScript(const ScenePtr& s, const pyb::object& path, const pyb::object& text,
                    const pyb::object& scriptOutput) {
    if (path.is_none() == text.is_none()) failValue("give a script path or text=, not both");
    const std::string file = path.is_none() ? std::string() : pyb::str(path).cast<std::string>();
    const std::string dir = file.empty() ? absoluteDir("./script") : absoluteDir(file);
    HeadlessScriptHost host(*s, dir,
                            scriptOutput.is_none() ? "" : pyb::str(scriptOutput).cast<std::string>());
    ScriptRunner runner(*s->editor, &host);
    ScriptResult r = file.empty() ? runner.runText(text.cast<std::string>()) : runner.runFile(file);
    for (const auto& w : r.warnings) warn((file.empty() ? std::string("script:") : file + ":") + w.substr(5));
    if (!r.ok) fail(file.empty() ? "script:" + r.error.substr(5) : r.error);
    pyb::dict out;
    out["lines"] = r.lines;
    out["commands"] = r.commands;
    out["quit"] = r.quit;
    out["warnings"] = r.warnings;
    return out;
}

// ---- the command line ------------------------------------------------------------------------------------

// `python3 -m easel ARGS`: the command line's parser and commands (app/main.cpp's, without the editor
// window). Returns the exit code; failures print "easel: <reason>" as easel does.
int commandLine(std::vector<std::string> args) {
    args.insert(args.begin(), "easel");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    app::CommandHooks hooks;
    hooks.beforeRun = [](const app::Options& o) {
        if (o.command == app::Command::Farm && o.farmAction == "submit")
            throw std::runtime_error("farm submit: run it with the easel executable (each task runs easel "
                                     "render through the program that submitted it)");
        if (o.command == app::Command::Edit)
            throw std::runtime_error("the editor window is the easel executable's; python3 -m easel runs the "
                                     "command-line commands (render, bench, info, convert, docs, farm)");
    };
    const int rc = app::runCommandLine(static_cast<int>(argv.size()), argv.data(), hooks);
    std::cout.flush();
    std::fflush(stdout);
    std::fflush(stderr);
    return rc;
}

RenderArgs renderArgs(const pyb::object& size, const pyb::object& targets, const pyb::object& output,
                      const pyb::object& scale, const pyb::object& quality, const pyb::object& dtype,
                      const pyb::object& aovs, bool allControls, bool bake, bool& single) {
    RenderArgs a;
    try {
        a.size = size.cast<std::pair<int, int>>();
    } catch (const pyb::cast_error&) {
        failType("size must be (width, height) in whole pixels");
    }
    single = pyb::isinstance<pyb::str>(targets);
    if (single)
        a.targets = {targets.cast<std::string>()};
    else
        a.targets = targets.cast<std::vector<std::string>>();
    if (!output.is_none()) a.output = pyb::str(output).cast<std::string>();
    if (!scale.is_none()) a.scale = scale.cast<double>();
    if (!quality.is_none()) a.quality = quality.cast<std::string>();
    if (!aovs.is_none()) {
        if (pyb::isinstance<pyb::str>(aovs))
            a.aovs = {aovs.cast<std::string>()};
        else
            a.aovs = aovs.cast<std::vector<std::string>>();
    }
    a.allControls = allControls;
    a.bake = bake;
    if (!dtype.is_none()) {
        const std::string d =
            pyb::str(pyb::module_::import("numpy").attr("dtype")(dtype)).cast<std::string>();
        if (d == "uint8")
            a.uint8 = true;
        else if (d != "float32")
            failValue("dtype: float32 or uint8, not " + d);
    }
    return a;
}

pyb::array readImageArray(const std::string& path) {
    return toArray(readImage(path), false);
}

} // namespace
} // namespace easel::py

PYBIND11_MODULE(_easel, m) {
    namespace pyb = pybind11;
    using namespace easel::py;
    using pyb::arg;
    m.doc() = "The native part of the easel module (see easel's documentation: docs/python.md).";

    pyb::module_ errors = pyb::module_::import("easel._errors");
    ErrorTypes& t = errorTypes();
    t.error = pyb::object(errors.attr("Error")).release().ptr();
    t.unknownName = pyb::object(errors.attr("UnknownNameError")).release().ptr();
    t.wrongType = pyb::object(errors.attr("WrongTypeError")).release().ptr();
    t.badValue = pyb::object(errors.attr("BadValueError")).release().ptr();
    t.warning = pyb::object(errors.attr("EaselWarning")).release().ptr();
    t.clampWarning = pyb::object(errors.attr("ClampWarning")).release().ptr();
    pyb::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Raise& r) {
            PyErr_SetString(r.type, r.message.c_str());
        } catch (const pyb::error_already_set&) {
            throw;
        } catch (const pyb::builtin_exception&) {
            throw;
        } catch (const std::exception& e) {
            // Everything the model, the renderer and the command-line code throw: the one-line reason.
            PyErr_SetString(errorTypes().error, easel::boundedLine(e.what()).c_str());
        }
    });

    bindScene(m);

    m.def(
        "open",
        [](const std::string& path) {
            auto s = std::make_shared<PyScene>(easel::app::openScene(path), path);
            s->savedRevision = s->editor->history().stateId();
            return s;
        },
        arg("path"), "A scene file (glTF, GLB, OBJ, PLY, OFF, STL); empty: the bundled demo.");
    m.def(
        "render",
        [](const ScenePtr& s, const pyb::object& size, const pyb::object& frame, const pyb::object& targets,
           const pyb::object& output, const pyb::object& scale, const pyb::object& quality,
           const pyb::object& dtype, const pyb::object& aovs, bool allControls, bool bake) {
            bool single = true;
            RenderArgs a =
                renderArgs(size, targets, output, scale, quality, dtype, aovs, allControls, bake, single);
            return render(s, a, frame, single);
        },
        arg("scene"), arg("size"), arg("frame"), arg("targets"), arg("output"), arg("scale"), arg("quality"),
        arg("dtype"), arg("aovs"), arg("all_controls"), arg("bake"));
    m.def(
        "render_sequence",
        [](const ScenePtr& s, const pyb::object& frames, const pyb::object& output, const pyb::object& size,
           const pyb::object& targets, const pyb::object& scale, const pyb::object& quality,
           const pyb::object& dtype, const pyb::object& aovs, bool allControls, bool bake, bool images,
           bool resume, const pyb::object& fps, const pyb::object& progress) {
            bool single = true;
            RenderArgs a =
                renderArgs(size, targets, output, scale, quality, dtype, aovs, allControls, bake, single);
            return renderSequence(s, a, frames, single, images, resume, fps, progress);
        },
        arg("scene"), arg("frames"), arg("output"), arg("size"), arg("targets"), arg("scale"), arg("quality"),
        arg("dtype"), arg("aovs"), arg("all_controls"), arg("bake"), arg("images"), arg("resume"), arg("fps"),
        arg("progress"));
    m.def("run_script", &runScript, arg("scene"), arg("path"), arg("text"), arg("script_output"));
    m.def("main", &commandLine, arg("argv"));
    m.def("read_image", &readImageArray, arg("path"),
          "An image file as float32 (height, width, channels), read as the renderer's tests read them.");
    m.def(
        "gpu_renderer",
        [] {
            shaders();
            return gpuState().context->rendererName();
        },
        "The OpenGL renderer the module renders with (starts the headless context).");
    m.def("_shutdown", &shutdown);
}
