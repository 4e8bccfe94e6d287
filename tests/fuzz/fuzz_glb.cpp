// Binary glTF (.glb) through the importer (the bytes are written to a private folder: importGltf reads a
// path).
#include "fuzz_support.h"
#include "io/gltf/gltf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = easel::fuzz::writeScratch("input.glb", data, size);
    easel::fuzz::expectCleanRefusal([&] { easel::importGltf(path); });
    return 0;
}
