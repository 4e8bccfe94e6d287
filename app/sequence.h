#pragma once
// `easel render` of a frame sequence: frame ranges, output name patterns, resumable and interruptible
// rendering with progress, and the per-frame evaluation of keys and animations.
#include "options.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace easel {
class Editor;
struct Scene;
namespace gpu {
class ShaderLibrary;
}
namespace render {
class Renderer;
}
} // namespace easel

namespace easel::app {

struct FrameRange {
    int first = 1, last = 1, step = 1;
    std::vector<int> frames() const; // first, first + step, ... <= last
};

// "A-B", "A-B:STEP" or "N" (negative frames allowed: "-5--1"). Throws "--frames: ..." on bad text.
FrameRange parseFrameRange(const std::string& text);

// Whether `pattern` holds a run of '#' (the frame number).
bool hasFramePattern(const std::string& pattern);
// The pattern with its last run of '#' replaced by the frame number, zero padded to the run's length
// ("shot.####.png", 7 -> "shot.0007.png"; -3 -> "shot.-003.png"). Without a run: the pattern itself.
std::string framePath(const std::string& pattern, int frame);

// A frame on disk is complete when it can be read completely (every part of a multi-part EXR) and has the
// expected size. (--resume and farm collect also compare its fingerprint: app/delivery.h.)
bool frameFileValid(const std::string& path, int width, int height);
// The sizes a frame of this render has: every part is at the delivery size (--size).
std::vector<std::pair<int, int>> frameSizes(const Options& o);
bool frameFileValid(const std::string& path, const std::vector<std::pair<int, int>>& sizes);

// The frames `o` asks for: --frames; else, for an output with a #### pattern, the scene's default range
// (app/shot.h, defaultFrameRange); else one frame, the one at the scene's current time.
FrameRange sequenceRange(const Options& o, const Scene& scene);

// Evaluates everything that varies with time at `frame` (time = frame / fps): painted keys and parameter
// keys through the editor's own evaluation, then the scene's node animations; uploads the changed painted
// values to the renderer's mesh cache. The same code for every frame, in any order.
void evaluateFrame(Editor& editor, render::Renderer& renderer, int frame);

// What a caller of renderSequence learns after each frame is written (or found valid with --resume).
struct FrameProgress {
    int frame = 0;
    size_t index = 0, count = 0;                // frames done (from 1) and in the sequence
    std::string path;                           // the file written (empty when the sequence writes none)
    bool skipped = false;                       // already valid on disk (--resume)
    double fps = 0.0, elapsed = 0.0, eta = 0.0; // frames per second rendered, seconds; eta NaN until known
};

// How renderSequence reports and stops, besides o.progress (the command line's reporting).
struct SequenceHooks {
    bool signals = true;           // SIGINT and SIGTERM stop the sequence after a complete frame
    std::vector<std::string> keep; // targets `rendered` reads besides o.target (kept whole each frame)
    std::function<void(int frame, const render::Renderer& renderer)> rendered; // each frame, once rendered
    std::function<void(const FrameProgress&)> progress; // each frame written or skipped
    std::function<bool()> stop; // asked after each frame: true stops the sequence (as SIGINT does)
    // The scene's contents when they are not its file's (app/delivery.h, sceneContentDigest): what the
    // frames' fingerprint (--resume) is made of then.
    std::string sceneDigest;
};

// The sequence `o` asks for, of `scene` (evaluated frame by frame in place), through `renderer` (set up by
// prepareRender). Writes each frame to framePath(o.output, frame), or nothing when o.output is empty.
// Returns the exit code (130 when stopped before the last frame).
int renderSequence(const Options& o, Scene& scene, gpu::ShaderLibrary& shaders, render::Renderer& renderer,
                   const SequenceHooks& hooks = {});

// Renders the sequence; returns the exit code (130 when interrupted by SIGINT after a complete frame).
int runSequence(const Options& o);

} // namespace easel::app
