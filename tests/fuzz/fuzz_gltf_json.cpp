// glTF JSON (.gltf) through the importer (importGltf reads a path: the bytes are written to a private
// folder that also holds seed.bin, the buffer the seed scene's JSON names).
#include "fuzz_support.h"
#include "io/gltf/gltf_import.h"
#include "io/scene_io.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    easel::saveScene(easel::fuzz::seedScene(), easel::fuzz::scratchDir() + "/seed.gltf");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = easel::fuzz::writeScratch("input.gltf", data, size);
    easel::fuzz::expectCleanRefusal([&] { easel::importGltf(path); });
    return 0;
}
