#pragma once
// What every file `easel render` writes carries and how its colour is transformed: the output colour
// transform (io/colour.h), the metadata (camera, frame, scene, style, quality, version) and the render's
// fingerprint, which --resume and `easel farm collect` compare before they keep a frame.
#include "io/colour.h"
#include "io/exr_file.h"
#include "options.h"

#include <functional>
#include <string>
#include <vector>

namespace easel {
struct Scene;
struct ViewCamera;
namespace render {
class Renderer;
}
} // namespace easel

namespace easel::app {

// The colour transform for Colour targets written to `output` (by its extension): --colorspace when
// given; else EXR scene-linear (the config's scene_linear role) and PNG through the config's default
// display and view. The config is --ocio, else $OCIO, else the built-in sRGB one.
ColourTransform outputColour(const Options& o, const std::string& output);

// A digest (16 hex digits) of everything that makes the image: the scene file's bytes (and the buffers
// and images a .gltf names), the preset and material preset files' bytes, the style, parameters, quality
// level and the quality file's bytes, size, render scale, target, AOVs, camera, clips, fps, colour
// space and OCIO config, the control and bake switches, and the easel version. Not the frame range,
// the output name or how progress is shown: every frame of one render has the same fingerprint.
// `style`: the style the render uses (after --preset and --style), whose quality file is read.
// `sceneDigest`: the scene's contents when they are not the file's (a scene edited in memory: the editor,
// Python; sceneContentDigest), else empty.
std::string renderFingerprint(const Options& o, const std::string& style,
                              const std::string& sceneDigest = "");
// A digest of a scene as it is in memory: of the glTF file it saves as.
std::string sceneContentDigest(const Scene& scene);

// The metadata of frame `frame` (text fields prefixed "easel/"; the camera matrices, fps and
// chromaticities as io/exr_file.h writes them).
FileMetadata frameMetadata(const Options& o, const Scene& scene, const ViewCamera& camera, int frame,
                           const std::string& fingerprint, const ColourTransform& colour);

// The fingerprint a file records ("easel/fingerprint"), or empty when it has none or cannot be read.
std::string fileFingerprint(const std::string& path);

// How a render's frames become files: the colour transform and fingerprint are chosen once; capture()
// reads a rendered frame back at the delivery size (on the GL thread) and returns the job that converts and
// writes it (on any thread).
class FrameWriter {
  public:
    FrameWriter(const Options& o, const std::string& style, const std::string& sceneDigest = "");
    // `aovs`: the parts of a multi-part EXR (app/aov.h, aovTargets); empty: o.target alone.
    std::function<void()> capture(const render::Renderer& renderer, const Scene& scene, int frame,
                                  const std::string& path, const std::vector<std::string>& aovs) const;
    const std::string& fingerprint() const { return fingerprint_; }
    const ColourTransform& colour() const { return colour_; }

  private:
    Options options_;
    ColourTransform colour_;
    std::string fingerprint_;
};

} // namespace easel::app
