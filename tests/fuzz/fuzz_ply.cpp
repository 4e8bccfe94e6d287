// PLY from bytes through Easel's own reader and the primitive builder (importMeshBytes): no crash, no hang,
// a scene or a clean refusal.
#include "fuzz_support.h"
#include "io/mesh/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    easel::fuzz::expectCleanRefusal([&] {
        easel::importMeshBytes(easel::MeshFormat::Ply, easel::fuzz::asText(data, size), "fuzz.ply",
                               "/nonexistent/fuzz");
    });
    return 0;
}
