#pragma once
// Speed/accuracy settings that approximate the same image (issue 16): render scale, target precision,
// anti-aliasing variant, shadow-map resolution and light count. They are not part of the
// look (the scene's style parameters are); `easel bench --ladder` measures what each costs and buys, and
// the quality levels (Draft / Preview / Final) are combinations picked from those measurements.
#include "style/style.h"

#include <optional>
#include <string>
#include <vector>

namespace easel {

// Precision of the render targets, per target class (TargetDecl::unbounded):
//   Declared: the formats the declarations give.
//   Low:      targets of 0..1 values (unbounded = false) in 8 bits; unbounded ones as declared.
//   Half:     every colour target at least 16-bit float (8-bit ones raised; a declared 32-bit float target,
//             such as oil's Lab and structure tensor, keeps its precision).
//   Full:     every colour target 32-bit float (RG16F/R16F become RGBA32F: the reference only).
// Depth stays 32-bit float in every case.
enum class TargetPrecision { Declared, Low, Half, Full };
// Off: no anti-aliasing (resampling only); Fast: 4 search steps each way; Full: 12 search steps.
enum class AntiAliasingMode { Off, Fast, Full };

struct RenderQuality {
    float renderScale = 0.0f; // 0 = the scene's renderScale parameter
    TargetPrecision precision = TargetPrecision::Declared;
    AntiAliasingMode antiAliasing = AntiAliasingMode::Full; // Off also when the antiAliasing parameter is
    int shadowMapSize = 1024;                               // texels per side
    int maxLights = 4;                                      // lights used per frame
    friend bool operator==(const RenderQuality&, const RenderQuality&) = default;
};

const char* precisionName(TargetPrecision p);
const char* antiAliasingName(AntiAliasingMode m);
std::optional<TargetPrecision> precisionFromName(const std::string& s);
std::optional<AntiAliasingMode> antiAliasingFromName(const std::string& s);

// The format a target gets under a precision setting.
TargetFormat targetFormatFor(const TargetDecl& decl, TargetPrecision precision);

// A named quality level with what it measured when it was derived (on `measuredOn`).
struct QualityLevel {
    std::string name; // "Draft", "Preview", "Final"
    RenderQuality settings;
    double ms = 0.0;     // GPU ms per frame (median)
    double psnrDb = 0.0; // against the ladder's reference frame
    double ssim = 0.0;
};

struct QualityLevels {
    std::string style;      // measured with this style
    std::string measuredOn; // "demo 960x540, llvmpipe ..."
    std::vector<QualityLevel> levels;
    const QualityLevel* find(const std::string& name) const; // case-insensitive
};

// JSON: {"style": S, "measuredOn": T, "levels": [{"name", "renderScale", "precision", "antiAliasing",
// "shadowMapSize", "maxLights", "ms", "psnrDb", "ssim"}]}. parseQualityLevels throws
// std::runtime_error naming `source` and the field on bad input.
std::string qualityLevelsToJson(const QualityLevels& levels);
QualityLevels parseQualityLevels(const std::string& text, const std::string& source);

} // namespace easel
