#pragma once
// Shot control for `easel render`: which glTF camera looks (--camera), which animation clips play
// (--animation) and the frame range a sequence renders when --frames is not given.
#include <string>
#include <utility>

namespace easel {
struct Scene;
}

namespace easel::app {

// The node whose camera --camera names: a camera's name, the name of a node holding a camera, or a
// camera's index in the file (cameras are matched case-insensitively). -1 for an empty spec (the first
// camera by node order, else a camera framing the scene). Throws naming the spec and listing the cameras.
int resolveCameraNode(const Scene& scene, const std::string& spec);

// Keeps only the clips --animation names in the scene's animations: a clip's name (case-insensitive) or
// index, or "all". Empty: the first clip, as glTF viewers play a file. Throws listing the clips.
void selectAnimations(Scene& scene, const std::string& spec);

// The frames a sequence renders without --frames: the file's timeline when it sets one (Easel's
// extension), else the range of the playing clips (their first to last key, at the timeline's fps:
// floor(first x fps) .. ceil(last x fps)), else the timeline's default.
std::pair<int, int> defaultFrameRange(const Scene& scene);

} // namespace easel::app
