// easel: the editor, headless rendering, benchmarks, scene info and conversion in one executable.
#include "bench_ladder.h"
#include "docs_command.h"
#include "editor_app.h"
#include "farm.h"
#include "headless.h"
#include "options.h"
#include "scene/message.h"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    using namespace easel::app;
    try {
        Options o = parseOptions(argc, argv);
        switch (o.command) {
        case Command::Help:
            std::fputs(usage().c_str(), stdout);
            return 0;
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
            return runEditor(o);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "easel: %s\n", easel::boundedLine(e.what()).c_str());
        return 1;
    }
    return 0;
}
