// Script lines (JSON lines, core/edit/script.h) run against an Editor on the seed scene, with no host
// (open, save, screenshot and quit are refused as the app's commands): a result, never an exception.
#include "edit/script.h"
#include "fuzz_support.h"

namespace {
const easel::Scene& baseScene() {
    static const easel::Scene s = easel::fuzz::seedScene();
    return s;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    easel::Scene scene = baseScene();
    easel::fuzz::expectCleanRefusal([&] {
        easel::Editor editor(scene);
        easel::ScriptRunner runner(editor);
        runner.runText(std::string(easel::fuzz::asText(data, size)));
    });
    return 0;
}
