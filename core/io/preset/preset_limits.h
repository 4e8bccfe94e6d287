#pragma once
// The limits every preset file is read under: style presets, material presets and the quality files
// (presets/quality/*.json). Each is read in time linear in its size; a file over a limit is refused with one
// line naming it, and a file with many problems gives a bounded list of warnings. docs/presets.md.
#include <cstddef>
#include <cstdint>

namespace easel {

// The largest preset or quality file read, in bytes. The shipped ones are under 2 KB and a preset holding
// every declared value of a style with all its control channels is under 10 KB; a larger file is refused
// with "<file>: the file is 5.2 MB; a preset is at most 1 MB".
inline constexpr uint64_t kMaxPresetFileBytes = 1'000'000;
// Arrays and objects nested deeper than this are refused (presets are three levels deep).
inline constexpr int kMaxPresetNesting = 64;
// Warnings kept per file; the rest are counted in one last warning "<file>: ... and K more warnings".
inline constexpr size_t kMaxPresetWarnings = 20;
// All unknown keys of a file make one warning, naming this many of them:
// "<file>: unknown keys ignored: a, b, c, d, e and 99,995 more".
inline constexpr size_t kMaxListedUnknownKeys = 5;

} // namespace easel
