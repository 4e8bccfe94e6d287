// easel: the editor, headless rendering, benchmarks, scene info and conversion in one executable.
#include "command_line.h"
#include "editor_app.h"

int main(int argc, char** argv) {
    using namespace easel::app;
    return runCommandLine(argc, argv, {runEditor, nullptr});
}
