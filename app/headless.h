#pragma once
#include "options.h"

namespace easel::app {
// `easel render`: one frame, headless, written to PNG or EXR. Returns the exit code.
int runRender(const Options& options);
// `easel bench`: per-pass GPU/CPU medians and counts as JSON on stdout. Returns the exit code.
int runBench(const Options& options);
// `easel info` and `easel convert`.
int runInfo(const Options& options);
int runConvert(const Options& options);
} // namespace easel::app
