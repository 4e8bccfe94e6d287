#pragma once
#include "options.h"

namespace easel::app {
// The editor window: viewport, panels, camera, brush, files. Returns the exit code.
int runEditor(const Options& options);
} // namespace easel::app
