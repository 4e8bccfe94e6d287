// glTF JSON (.gltf) through the importer with a structure-aware mutator (gltf_mutator.h): the document is
// parsed and one field that sizes or locates data (accessors, buffer views, buffers, animation samplers
// and channels, skins, morph targets and weights) is set to a value that stresses its check, deleted or
// duplicated, then written back; the data-URI buffers stay intact. Same entry point as fuzz_gltf_json
// (importGltf on a private folder that also holds seed.bin); prints at exit how many executions reached
// the animation reader.
#include "fuzz_support.h"
#include "gltf_mutator.h"
#include "io/scene_io.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    easel::saveScene(easel::fuzz::seedScene(), easel::fuzz::scratchDir() + "/seed.gltf");
    easel::fuzz::gltf::reportAtExit();
    return 0;
}

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
    return easel::fuzz::gltf::mutate(data, size, maxSize, seed, false);
}

extern "C" size_t LLVMFuzzerCustomCrossOver(const uint8_t* data1, size_t size1, const uint8_t* data2,
                                            size_t size2, uint8_t* out, size_t maxOutSize,
                                            unsigned int seed) {
    return easel::fuzz::gltf::crossOver(data1, size1, data2, size2, out, maxOutSize, seed, false);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    easel::fuzz::gltf::importCounted(easel::fuzz::writeScratch("input.gltf", data, size), data, size);
    return 0;
}
