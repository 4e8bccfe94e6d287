#pragma once
// Brush settings and the per-vertex maths of a dab. docs/brush.md states every formula and constant here.
#include "scene/control.h"

#include <optional>
#include <string>
#include <string_view>

namespace easel {

enum class BrushMode { Add, Subtract, Set, Smooth, Erase };
enum class Falloff { Smooth, Linear, Constant };
enum class RadiusUnit { Pixels, World };

// MNPR's PaintFX: each dab adds or subtracts value * 0.2 (its default opacity), accumulating unclamped.
inline constexpr float kDefaultStrength = 0.2f;
// Strength is a factor on the value; it is clamped to 0..kMaxStrength (100 = a hundred times the value).
inline constexpr float kMaxStrength = 100.0f;
// Painted values are unclamped in the usual sense but kept finite: every written value and every brush
// value is clamped to +-kPaintValueLimit, so repeated strength-100 dabs never overflow to infinity.
inline constexpr float kPaintValueLimit = 1.0e6f;
// MNPR's flood adds half the value to every vertex of the selection.
inline constexpr float kFloodScale = 0.5f;
// Dabs along a stroke are placed every kDabSpacing * radius (in pixels, along the cursor path).
inline constexpr float kDabSpacing = 0.25f;

struct BrushSettings {
    ControlChannel channel{ControlMap::Pigment, 2}; // pigment.density
    BrushMode mode = BrushMode::Add;
    Falloff falloff = Falloff::Smooth;
    float radius = 30.0f; // in `unit`
    RadiusUnit unit = RadiusUnit::Pixels;
    float strength = kDefaultStrength;
    float value = 1.0f;                     // added (Add), subtracted (Subtract) or approached (Set)
    bool mirror[3] = {false, false, false}; // X, Y, Z, in the node's local space
    bool frontFacesOnly = true;
};

// Falloff weight at normalised distance d = distance / radius (0 at the centre, 1 at the rim), in 0..1:
//   constant: 1;  linear: 1 - d;  smooth: 1 - (3 d^2 - 2 d^3)  (an inverted smoothstep).
// d outside 0..1 (and NaN) gives 0.
float falloffWeight(Falloff f, float d);

// New value of one channel at a vertex for a dab with weight w (falloffWeight), current value `current`
// and, for Smooth, `neighbourMean` (mean of the one-ring neighbours). With a = strength * w:
//   add:      current + value * a
//   subtract: current - value * a
//   set:      current + (value - current) * min(a, 1)
//   smooth:   current + (neighbourMean - current) * min(a, 1)
//   erase:    current * (1 - min(a, 1))       (reaches 0 at a >= 1)
// The result is clamped to +-kPaintValueLimit; a non-finite result leaves `current` unchanged.
float brushValue(const BrushSettings& b, float w, float current, float neighbourMean);

// Brings settings into their valid ranges (strength 0..kMaxStrength, value +-kPaintValueLimit, radius >= 0).
// Returns an error naming the field when a number is not finite; the settings are then left as they were.
std::optional<std::string> sanitizeBrush(BrushSettings& b);

std::string_view brushModeName(BrushMode m);
std::optional<BrushMode> parseBrushMode(std::string_view s);
std::string_view falloffName(Falloff f);
std::optional<Falloff> parseFalloff(std::string_view s);

} // namespace easel
