#pragma once
// `easel docs params --style NAME [--update PAGE.md]`: the manual's parameter reference, generated from the
// declarations (style/param_docs.h).
#include "options.h"

namespace easel::app {

int runDocs(const Options& o);

} // namespace easel::app
