#pragma once
// The measured quality levels of a style: presets/quality/<style>.json (written by
// `easel bench --ladder --write-levels`).
#include "style/quality.h"

#include <optional>
#include <string>

namespace easel {

// The presets/quality folder of the source tree.
std::string qualityPresetDir();

// The levels measured for `style` (<dir>/<style>.json); falls back to the framework's file, whose settings
// are the same framework settings, and returns nullopt when neither exists. Sets `usedFile` to the file
// read. Throws std::runtime_error naming the file and field on a malformed file.
std::optional<QualityLevels> loadQualityLevels(const std::string& dir, const std::string& style,
                                               std::string* usedFile = nullptr);

} // namespace easel
