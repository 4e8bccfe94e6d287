#pragma once
// `easel bench --ladder`: frame time against error for every speed/accuracy setting (issue 16).
#include "options.h"

namespace easel::app {

// Measures the ladder, prints (or writes to --output) its JSON, draws the plots (--plot, default
// ladder.png, and its -kernels.png sibling) and, with --write-levels FILE, the quality levels derived from
// it. Returns the exit code.
int runLadder(const Options& options);

} // namespace easel::app
