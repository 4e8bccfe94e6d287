// Dab cost against mesh size with the same number of vertices in reach (~1000): the issue asks that the
// 2M-vertex mesh costs at most twice the 10k one, and that a 1M-vertex dab stays under 16 ms of CPU.
// Grids of n x n vertices over the unit square; the world radius keeps pi r^2 / h^2 = 1000 vertices.
#include "../unit/grid_mesh.h"
#include "paint/dab.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

using namespace easel;

namespace {
struct BenchScene {
    Scene scene;
    SceneIndex index;
    float spacing = 0.0f;
};

BenchScene& sceneFor(int n) {
    static std::map<int, std::unique_ptr<BenchScene>> cache;
    auto& slot = cache[n];
    if (!slot) {
        slot = std::make_unique<BenchScene>();
        slot->spacing = 1.0f / static_cast<float>(n);
        testing::addNode(slot->scene, testing::makeGridPrimitive(n, slot->spacing), "grid");
        slot->index.get(slot->scene, 0, 0); // build outside the timing
    }
    return *slot;
}

void runDab(benchmark::State& state, bool frontFacesOnly) {
    const int n = static_cast<int>(state.range(0));
    BenchScene& b = sceneFor(n);
    BrushSettings brush;
    brush.channel = {ControlMap::Pigment, 2};
    brush.frontFacesOnly = frontFacesOnly;
    const float radius = b.spacing * std::sqrt(1000.0f / 3.14159265f);
    const std::vector<PaintTarget> targets{{0, 0, 0}};
    const DabView view{{0.0f, 0.0f, 2.0f}, {0.0f, 0.0f, -1.0f}, false};
    StrokeRecorder recorder;
    size_t inReach = 0;
    int i = 0;
    for (auto _ : state) {
        // Wander a little so that the dabs do not hit one cached spot.
        glm::vec3 centre(0.05f * std::sin(0.1f * static_cast<float>(i)),
                         0.05f * std::cos(0.13f * static_cast<float>(i)), 0.0f);
        DabResult r = applyDab(b.scene, b.index, brush, targets, centre, radius, view, &recorder);
        inReach = r.inReach;
        benchmark::DoNotOptimize(r.written);
        ++i;
    }
    state.counters["vertices"] = static_cast<double>(n) * n;
    state.counters["inReach"] = static_cast<double>(inReach);
}

void BM_Dab(benchmark::State& state) {
    runDab(state, false);
}
void BM_DabFrontFacesOnly(benchmark::State& state) {
    runDab(state, true);
}
} // namespace

BENCHMARK(BM_Dab)->Arg(100)->Arg(317)->Arg(1000)->Arg(1415)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DabFrontFacesOnly)->Arg(100)->Arg(317)->Arg(1000)->Arg(1415)->Unit(benchmark::kMicrosecond);
