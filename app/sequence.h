#pragma once
// `easel render` of a frame sequence: frame ranges, output name patterns, resumable and interruptible
// rendering with progress, and the per-frame evaluation of keys and animations.
#include "options.h"

#include <optional>
#include <string>
#include <vector>

namespace easel {
class Editor;
struct Scene;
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

// A frame on disk is valid when it can be read completely (every part of a multi-part EXR) and has the
// expected size.
bool frameFileValid(const std::string& path, int width, int height);
// The sizes a frame of this render may have: the output size, and the render-scaled size when it differs
// (internal targets are rendered at --scale or the scene's renderScale).
std::vector<std::pair<int, int>> frameSizes(const Scene& scene, const Options& o);
bool frameFileValid(const std::string& path, const std::vector<std::pair<int, int>>& sizes);

// The frames `o` asks for: --frames, else the scene's timeline range (firstFrame..lastFrame).
FrameRange sequenceRange(const Options& o, int sceneFirst, int sceneLast);

// Evaluates everything that varies with time at `frame` (time = frame / fps): painted keys and parameter
// keys through the editor's own evaluation, then the scene's node animations; uploads the changed painted
// values to the renderer's mesh cache. The same code for every frame, in any order.
void evaluateFrame(Editor& editor, render::Renderer& renderer, int frame);

// Renders the sequence; returns the exit code (130 when interrupted by SIGINT after a complete frame).
int runSequence(const Options& o);

} // namespace easel::app
