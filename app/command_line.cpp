#include "command_line.h"

#include "bench_ladder.h"
#include "docs_command.h"
#include "farm.h"
#include "headless.h"
#include "scene/message.h"
#include "version.h"

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

namespace easel::app {
namespace {

int fail(const std::exception& e, int code) {
    std::fflush(stdout);
    std::fprintf(stderr, "easel: %s\n", boundedLine(e.what()).c_str());
    return code;
}

} // namespace

int runCommandLine(int argc, char** argv, const CommandHooks& hooks) {
    Options o;
    try {
        o = parseOptions(argc, argv);
    } catch (const std::exception& e) {
        return fail(e, kExitUsage);
    }
    try {
        if (hooks.beforeRun) hooks.beforeRun(o);
        switch (o.command) {
        case Command::Help: {
            if (!o.helpFor.empty() && !hasHelp(o.helpFor))
                throw UsageError("help: no command '" + o.helpFor +
                                 "' (commands: edit, render, bench, info, convert, docs, farm)");
            std::fputs(usage(o.helpFor).c_str(), stdout);
            return kExitOk;
        }
        case Command::Version:
            std::printf("easel %s\n", versionString().c_str());
            return kExitOk;
        case Command::Render:
            return runRender(o);
        case Command::Bench:
            return o.ladder ? runLadder(o) : runBench(o);
        case Command::Info:
            return runInfo(o);
        case Command::Convert:
            return runConvert(o);
        case Command::Farm:
            return runFarm(o);
        case Command::Docs:
            return runDocs(o);
        case Command::Edit:
            if (!hooks.edit) throw UsageError("the editor window is the easel executable's");
            return hooks.edit(o);
        }
    } catch (const UsageError& e) {
        return fail(e, kExitUsage);
    } catch (const std::exception& e) {
        return fail(e, kExitFailed);
    }
    return kExitOk;
}

} // namespace easel::app
