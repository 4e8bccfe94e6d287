#pragma once
// Colour management through OpenColorIO: the output transform of rendered colour (EXR beauty scene-linear
// or display-referred, PNG in the display's space) and the editor's view transform, from one config.
//
// Easel's styles paint in display-referred sRGB (paper white is 1.0). In a config that colour space is the
// role `texture_paint`, or else the colour space named "sRGB". The built-in config (used unless $OCIO or
// --ocio names one) holds:
//   "Linear Rec.709 (sRGB)"  scene-linear, the reference (roles scene_linear, reference, rendering)
//   "sRGB"                   the sRGB encoding of it, IEC 61966-2-1 (roles texture_paint, color_picking,
//                            default); display "sRGB", view "Standard"
//   "Raw"                    data, never transformed (role data)
#include "scene/image.h"

#include <memory>
#include <string>
#include <vector>

namespace easel {

class ColourTransform {
  public:
    ColourTransform(); // the identity
    ~ColourTransform();
    ColourTransform(const ColourTransform&);
    ColourTransform& operator=(const ColourTransform&);

    bool identity() const;
    const std::string& description() const { return description_; } // "sRGB -> Linear Rec.709 (sRGB)"
    const std::string& destination() const { return destination_; } // the colour space written
    // Converts RGB in place (alpha and further channels untouched); `channels` per pixel (3 or more).
    void apply(float* pixels, size_t pixelCount, int channels) const;
    void apply(Image& image) const {
        if (image.channels > 0)
            apply(image.pixels.data(), image.pixels.size() / static_cast<size_t>(image.channels),
                  image.channels);
    }
    // The transform sampled on a size^3 grid over 0..1 (red fastest), RGBA with alpha 1: a lookup table
    // for a display (the editor's view transform).
    std::vector<float> lut(int size) const;

  private:
    friend class ColourConfig;
    struct Impl;
    std::shared_ptr<const Impl> impl_;
    std::string description_, destination_;
};

class ColourConfig {
  public:
    // The built-in sRGB config (above).
    static ColourConfig builtIn();
    // An OCIO config file. Throws std::runtime_error naming the file and the problem.
    static ColourConfig fromFile(const std::string& path);
    // `path` when given (--ocio), else $OCIO when set, else the built-in config.
    static ColourConfig select(const std::string& path);

    const std::string& source() const { return source_; } // "built-in" or the config's path
    std::vector<std::string> colourSpaces() const;
    std::string renderSpace() const;      // what Easel renders (texture_paint, else "sRGB")
    std::string sceneLinearSpace() const; // the role scene_linear
    std::string defaultDisplay() const;
    std::string defaultView() const;

    // Rendered colour into `space` (a colour space or role of the config, case-insensitive). Throws naming
    // the config and listing its colour spaces when there is no such space.
    ColourTransform toSpace(const std::string& space) const;
    // Rendered colour through the config's default display and view (what a monitor shows).
    ColourTransform toDisplay() const;

  private:
    struct Impl;
    std::shared_ptr<const Impl> impl_;
    std::string source_;
};

} // namespace easel
