#include "sequence.h"

#include "aov.h"
#include "delivery.h"
#include "edit/editor.h"
#include "headless.h"
#include "io/files.h"
#include "io/image.h"
#include "scene/animation.h"
#include "shot.h"
#include "style/style.h"

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <future>
#include <iostream>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace easel::app {
namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onStopSignal(int) {
    g_stop = 1;
}

// Installs SIGINT/SIGTERM handlers for the lifetime of the object, restoring the previous ones after.
struct StopSignals {
    StopSignals() {
        g_stop = 0;
        previousInt_ = std::signal(SIGINT, onStopSignal);
        previousTerm_ = std::signal(SIGTERM, onStopSignal);
    }
    ~StopSignals() {
        std::signal(SIGINT, previousInt_);
        std::signal(SIGTERM, previousTerm_);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

  private:
    void (*previousInt_)(int) = SIG_DFL;
    void (*previousTerm_)(int) = SIG_DFL;
};

int parseFrame(const std::string& text, const std::string& whole) {
    char* end = nullptr;
    long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < -1000000 || v > 10000000)
        throw std::runtime_error("--frames: expected A-B[:STEP] or N (whole frame numbers), got '" + whole +
                                 "'");
    return static_cast<int>(v);
}

std::string clockText(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--:--";
    long s = std::lround(seconds);
    char buf[32];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
    return buf;
}

// Progress on stderr (a bar on a terminal, plain lines otherwise) or JSON lines on stdout.
class Reporter {
  public:
    Reporter(Progress mode, size_t count) : count_(count) {
        mode_ = mode == Progress::Auto ? (isatty(STDERR_FILENO) ? Progress::Bar : Progress::Lines) : mode;
        start_ = std::chrono::steady_clock::now();
    }

    FrameProgress frame(int frame, size_t index, const std::string& path, bool skipped) {
        if (skipped)
            ++skipped_;
        else
            ++rendered_;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double fps = rendered_ > 0 && elapsed > 0 ? static_cast<double>(rendered_) / elapsed : 0.0;
        const size_t done = index + 1;
        const double eta = fps > 0 ? static_cast<double>(count_ - done) / fps : NAN;
        const FrameProgress progress{frame, done, count_, path, skipped, fps, elapsed, eta};
        switch (mode_) {
        case Progress::Json: {
            nlohmann::json j = {{"event", skipped ? "skipped" : "frame"},
                                {"frame", frame},
                                {"index", done},
                                {"count", count_},
                                {"path", path},
                                {"fps", fps},
                                {"elapsed", elapsed}};
            j["eta"] = std::isfinite(eta) ? nlohmann::json(eta) : nlohmann::json(nullptr);
            std::cout << j.dump() << std::endl;
            break;
        }
        case Progress::Lines:
            std::fprintf(stderr, "easel: frame %d (%zu of %zu) %s %s  %.2f frames/s  ETA %s\n", frame, done,
                         count_, skipped ? "already valid:" : "written:", path.c_str(), fps,
                         clockText(eta).c_str());
            break;
        case Progress::Bar: {
            const int width = 30;
            int filled = static_cast<int>(static_cast<double>(width) * static_cast<double>(done) /
                                          static_cast<double>(std::max<size_t>(count_, 1)));
            std::string bar(static_cast<size_t>(filled), '#');
            bar.resize(static_cast<size_t>(width), '.');
            std::fprintf(stderr, "\r[%s] frame %zu of %zu (%d)  %.2f frames/s  ETA %s   ", bar.c_str(), done,
                         count_, frame, fps, clockText(eta).c_str());
            if (done == count_) std::fputc('\n', stderr);
            std::fflush(stderr);
            break;
        }
        default:
            break;
        }
        return progress;
    }

    void finish(bool interrupted, int lastFrame) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (mode_ == Progress::Json) {
            std::cout << nlohmann::json({{"event", interrupted ? "interrupted" : "done"},
                                         {"rendered", rendered_},
                                         {"skipped", skipped_},
                                         {"count", count_},
                                         {"elapsed", elapsed}})
                             .dump()
                      << std::endl;
            return;
        }
        if (mode_ == Progress::Bar && interrupted) std::fputc('\n', stderr);
        if (interrupted)
            std::fprintf(stderr,
                         "easel: interrupted after frame %d: %zu frames written, %zu already valid; every "
                         "written frame is complete (rerun with --resume to finish)\n",
                         lastFrame, rendered_, skipped_);
        else if (mode_ != Progress::None)
            std::fprintf(stderr, "easel: %zu frames written, %zu already valid, in %.1f s\n", rendered_,
                         skipped_, elapsed);
    }

  private:
    Progress mode_;
    size_t count_, rendered_ = 0, skipped_ = 0;
    std::chrono::steady_clock::time_point start_;
};

} // namespace

std::vector<int> FrameRange::frames() const {
    std::vector<int> out;
    for (long f = first; f <= last; f += step) out.push_back(static_cast<int>(f));
    return out;
}

FrameRange parseFrameRange(const std::string& text) {
    FrameRange r;
    std::string body = text;
    auto colon = body.find(':');
    if (colon != std::string::npos) {
        r.step = parseFrame(body.substr(colon + 1), text);
        if (r.step < 1) throw std::runtime_error("--frames: STEP must be at least 1, got '" + text + "'");
        body = body.substr(0, colon);
    }
    // The separating '-' is the first one after the first character (A may be negative).
    auto dash = body.find('-', 1);
    if (dash == std::string::npos) {
        r.first = r.last = parseFrame(body, text);
    } else {
        r.first = parseFrame(body.substr(0, dash), text);
        r.last = parseFrame(body.substr(dash + 1), text);
    }
    if (r.last < r.first)
        throw std::runtime_error("--frames: the last frame comes before the first in '" + text + "'");
    if (static_cast<long>(r.last) - r.first > 1000000)
        throw std::runtime_error("--frames: more than a million frames in '" + text + "'");
    return r;
}

bool hasFramePattern(const std::string& pattern) {
    auto slash = pattern.rfind('/');
    return pattern.find('#', slash == std::string::npos ? 0 : slash + 1) != std::string::npos;
}

std::string framePath(const std::string& pattern, int frame) {
    auto slash = pattern.rfind('/');
    const size_t nameStart = slash == std::string::npos ? 0 : slash + 1;
    auto end = pattern.rfind('#');
    if (end == std::string::npos || end < nameStart) return pattern;
    size_t begin = end;
    while (begin > nameStart && pattern[begin - 1] == '#') --begin;
    const int width = static_cast<int>(end - begin + 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%0*d", width, frame);
    return pattern.substr(0, begin) + buf + pattern.substr(end + 1);
}

bool frameFileValid(const std::string& path, int width, int height) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        (void)OIIO::geterror(); // clear OIIO's message: a missing frame is not an error here
        return false;
    }
    const OIIO::ImageSpec spec = in->spec();
    if (spec.width != width || spec.height != height || spec.nchannels <= 0) return false;
    std::vector<float> px(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                          static_cast<size_t>(spec.nchannels));
    bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data());
    // A multi-part file is valid when every part reads.
    for (int s = 1; ok && in->seek_subimage(s, 0); ++s) {
        const OIIO::ImageSpec& p = in->spec();
        std::vector<float> part(static_cast<size_t>(p.width) * static_cast<size_t>(p.height) *
                                static_cast<size_t>(p.nchannels));
        ok = in->read_image(s, 0, 0, p.nchannels, OIIO::TypeDesc::FLOAT, part.data());
    }
    (void)in->geterror();
    in->close();
    return ok;
}

std::vector<std::pair<int, int>> frameSizes(const Options& o) {
    return {{o.width, o.height}};
}

bool frameFileValid(const std::string& path, const std::vector<std::pair<int, int>>& sizes) {
    for (const auto& [w, h] : sizes)
        if (frameFileValid(path, w, h)) return true;
    return false;
}

FrameRange sequenceRange(const Options& o, const Scene& scene) {
    if (!o.frameSpec.empty()) return parseFrameRange(o.frameSpec);
    // A still (no #### in the name): the frame at the scene's current time.
    if (!hasFramePattern(o.output)) {
        const double fps = scene.timeline.fps > 0.0 ? scene.timeline.fps : 24.0;
        const double f = std::round(scene.timeline.time * fps);
        const int frame = std::isfinite(f) && std::abs(f) < 1e7 ? static_cast<int>(f) : 0;
        return {frame, frame, 1};
    }
    const auto [sceneFirst, sceneLast] = defaultFrameRange(scene);
    if (sceneLast < sceneFirst)
        throw std::runtime_error("the scene's frame range " + std::to_string(sceneFirst) + ".." +
                                 std::to_string(sceneLast) + " is empty; give --frames A-B");
    return {sceneFirst, sceneLast, 1};
}

void evaluateFrame(Editor& editor, render::Renderer& renderer, int frame) {
    editor.setFrame(frame); // painted keys, parameter keys and glTF animations: the editor timeline's own
    Scene& scene = editor.scene();
    SceneChanges& ch = editor.changes();
    for (const VertexRange& r : ch.painted) {
        if (r.mesh < 0 || static_cast<size_t>(r.mesh) >= scene.meshes.size()) continue;
        const auto& prims = scene.meshes[static_cast<size_t>(r.mesh)].primitives;
        if (r.primitive < 0 || static_cast<size_t>(r.primitive) >= prims.size()) continue;
        renderer.meshes().updateControls(prims[static_cast<size_t>(r.primitive)], r.map, r.first,
                                         r.last - r.first + 1);
    }
    ch.clear();
}

namespace {

// The output's checks, before anything is loaded or rendered.
void checkSequenceOutput(const Options& o) {
    const std::string ext = lowerExtension(o.output);
    const bool exr = ext == ".exr";
    if (!exr && ext != ".png") throw std::runtime_error("--output: use a .png or .exr file name");
    if (!o.aovs.empty() && !exr)
        throw std::runtime_error("--aov: the output must be an .exr file (multi-part)");
}

} // namespace

int runSequence(const Options& o) {
    checkSequenceOutput(o);
    Headless h(o);
    return renderSequence(o, h.scene, h.shaders, h.renderer);
}

int renderSequence(const Options& o, Scene& scene, gpu::ShaderLibrary& shaders, render::Renderer& renderer,
                   const SequenceHooks& hooks) {
    const bool writes = !o.output.empty();
    if (writes) checkSequenceOutput(o);
    const bool exr = lowerExtension(o.output) == ".exr";
    std::set<std::string> keep(hooks.keep.begin(), hooks.keep.end());
    keep.insert(o.target);
    renderer.keepTargets(keep);
    if (!o.aovs.empty()) renderer.setTargetSharing(false); // every AOV is read after its frame
    if (o.fps > 0.0) scene.timeline.fps = o.fps;
    const FrameRange range = sequenceRange(o, scene);
    const std::vector<int> frames = range.frames();
    if (writes && frames.size() > 1 && !hasFramePattern(o.output))
        throw std::runtime_error("--output: " + std::to_string(frames.size()) +
                                 " frames need a frame-number pattern in the name, e.g. shot.####.png");

    // The scene's camera may be animated: it is evaluated per frame. Without one, the camera framing the
    // scene as loaded serves every frame (it must not follow animated bounds, or frames would not agree).
    const int cameraNode = resolveCameraNode(scene, o.camera);
    const bool sceneCamera = cameraNode >= 0 || firstSceneCamera(scene, o.width, o.height).has_value();
    const ViewCamera framed = cameraFor(scene, o.width, o.height, cameraNode);
    auto camera = [&] { return sceneCamera ? cameraFor(scene, o.width, o.height, cameraNode) : framed; };

    // A frame on disk is kept only when it is complete, of the delivery size and of this render's
    // fingerprint (the same scene contents, settings and easel version).
    const FrameWriter writer(o, scene.stylization.style, hooks.sceneDigest);
    auto valid = [&](const std::string& path) {
        return frameFileValid(path, o.width, o.height) && fileFingerprint(path) == writer.fingerprint();
    };

    Editor editor(scene);
    const render::Extent size{o.width, o.height};
    std::optional<int> previous; // the frame the renderer's history (velocity, previous depth) holds
    auto renderAt = [&](int frame) {
        evaluateFrame(editor, renderer, frame);
        renderer.render(scene, camera(), size, o.scale);
        previous = frame;
    };

    // The output folder is made when missing (a farm's shot folder, for example).
    const std::filesystem::path parent = std::filesystem::path(o.output).parent_path();
    if (writes && !parent.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(parent, ec);
        if (ec)
            throw std::runtime_error("--output: cannot create the folder '" + parent.string() + "' (" +
                                     ec.message() + ")");
    }

    std::optional<StopSignals> signals;
    if (hooks.signals)
        signals.emplace();
    else
        g_stop = 0; // the caller stops the sequence (hooks.stop), not a signal handled before
    Reporter report(o.progress, frames.size());
    auto reported = [&](int frame, size_t index, const std::string& path, bool skipped) {
        const FrameProgress p = report.frame(frame, index, path, skipped);
        if (hooks.progress) hooks.progress(p);
    };
    std::vector<std::string> targets;
    bool checked = false, interrupted = false;
    int last = frames.empty() ? 0 : frames.front();

    // Frames are encoded and written on a second thread while the next one renders (reading the targets
    // back stays on this thread, which owns the GL context). One write in flight at most; its failure is
    // rethrown here, and it always completes before easel exits.
    std::future<void> writing;
    struct InFlight {
        int frame;
        size_t index;
        std::string path;
    };
    std::optional<InFlight> inFlight;
    auto settle = [&] {
        if (!writing.valid()) return;
        writing.get();
        const InFlight done = *inFlight;
        inFlight.reset();
        reported(done.frame, done.index, done.path, false);
    };

    for (size_t i = 0; i < frames.size(); ++i) {
        const int f = frames[i];
        const std::string path = writes ? framePath(o.output, f) : std::string();
        if (writes && o.resume && valid(path)) {
            settle();
            reported(f, i, path, true);
        } else {
            // One warm-up frame: the renderer's history is always that of the frame before, so a frame
            // comes out the same alone, in a sequence, in a chunk or after a skip.
            if (previous != f - 1) renderAt(f - 1);
            renderAt(f);
            if (!checked) {
                checkShaders(shaders);
                checkTarget(renderer, o.target);
                if (writes && !exr && !isDisplayTarget(renderer.graph(), o.target))
                    std::fprintf(stderr,
                                 "easel: warning: '%s' is a float target; PNG clamps it to 0..1 (use .exr to "
                                 "keep values)\n",
                                 o.target.c_str());
                if (!o.aovs.empty()) targets = aovTargets(renderer.graph(), o.target, o.aovs);
                checked = true;
            }
            if (hooks.rendered) hooks.rendered(f, renderer);
            std::function<void()> write;
            if (writes) write = writer.capture(renderer, scene, f, path, targets);
            settle();
            if (writes) {
                writing = std::async(std::launch::async, std::move(write));
                inFlight = InFlight{f, i, path};
            } else {
                reported(f, i, path, false);
            }
        }
        last = f;
        if ((g_stop || (hooks.stop && hooks.stop())) && i + 1 < frames.size()) {
            interrupted = true;
            break;
        }
    }
    settle();
    report.finish(interrupted, last);
    return interrupted ? 130 : 0;
}

} // namespace easel::app
