#pragma once
// The `easel` command line as one function: parse, run the command, print a failure as one line, return
// the exit code (app/options.h lists them). The executable and `python3 -m easel` both run it; each says
// how it runs the commands it alone has (the editor window; farm submit needs the executable).
#include "options.h"

#include <functional>

namespace easel::app {

struct CommandHooks {
    std::function<int(const Options&)> edit;       // the editor window (none: refused)
    std::function<void(const Options&)> beforeRun; // may throw to refuse a command
};

int runCommandLine(int argc, char** argv, const CommandHooks& hooks);

} // namespace easel::app
