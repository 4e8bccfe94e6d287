// Material preset files from text (parseMaterialPreset), then applied to a material: a preset or an
// error, never an exception.
#include "fuzz_support.h"
#include "io/preset/preset_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    easel::fuzz::expectCleanRefusal([&] {
        easel::PresetLoad<easel::MaterialPreset> r = easel::parseMaterialPreset(
            std::string(easel::fuzz::asText(data, size)), "fuzz.json", "/nonexistent/fuzz");
        if (r.ok()) {
            easel::Material m;
            std::vector<easel::Texture> textures;
            easel::applyMaterialPreset(*r.preset, m, textures);
        }
    });
    return 0;
}
