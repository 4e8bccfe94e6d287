// Style preset files from text (parseStylePreset): a preset or an error, never an exception.
#include "fuzz_support.h"
#include "io/preset/preset_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    easel::fuzz::expectCleanRefusal([&] {
        easel::PresetLoad<easel::StylePreset> r = easel::parseStylePreset(
            std::string(easel::fuzz::asText(data, size)), "fuzz.json", "/nonexistent/fuzz");
        if (r.ok()) {
            easel::Stylization s;
            easel::applyStylePreset(*r.preset, s);
        }
    });
    return 0;
}
