// Writes the benchmark scene: the demo still life plus a field of 72 spheres, about 294,000 triangles
// (at least the paper's 288,800). Usage: easel_make_bench_scene OUT.glb
#include "io/scene_io.h"
#include "scene/primitives.h"

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT.glb\n", argv[0]);
        return 2;
    }
    easel::Scene s = easel::makeDemoScene();
    for (int i = 0; i < 72; ++i) {
        float x = -3.0f + static_cast<float>(i % 9) * 0.75f, z = 2.2f + static_cast<float>(i / 9) * 0.6f;
        glm::vec3 colour(0.3f + 0.08f * static_cast<float>(i % 7), 0.35f + 0.05f * static_cast<float>(i % 5),
                         0.7f);
        easel::addObject(s, "Sphere" + std::to_string(i), easel::makeSphere(0.25f, 64, 32), colour,
                         glm::vec3(x, 0.25f, z));
    }
    try {
        easel::saveScene(s, argv[1]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    std::printf("%s: %zu triangles, %zu vertices\n", argv[1], s.triangleCount(), s.vertexCount());
    return 0;
}
