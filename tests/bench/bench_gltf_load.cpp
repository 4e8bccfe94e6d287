// Load time and peak memory of a 288,800-triangle scene (a 380 x 380 quad grid, painted), through
// loadScene (tinygltf + checks + OpenMesh + painted values) beside tinygltf's parse alone of the same file.
// Prints both, their ratio, and the peak resident memory each adds.
#include "io/gltf/tinygltf_config.h"
#include "io/scene_io.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <malloc.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace easel;

namespace {

constexpr int kQuads = 380; // 380 * 380 * 2 = 288,800 triangles

long statusKiB(const char* field) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(field, 0) == 0) return std::stol(line.substr(std::strlen(field)));
    return -1;
}
// Resets the kernel's peak-RSS counter (VmHWM) so that each benchmark measures its own peak.
void resetPeak() {
    std::ofstream("/proc/self/clear_refs") << "5";
}

const std::string& sceneFile() {
    static const std::string path = [] {
        Scene s;
        std::vector<glm::vec3> positions;
        for (int y = 0; y <= kQuads; ++y)
            for (int x = 0; x <= kQuads; ++x)
                positions.push_back({x * 0.01f, y * 0.01f, 0.02f * std::sin(x * 0.1f + y * 0.07f)});
        // Build the geometry through a glTF file of its own so the benchmark file is an ordinary export.
        Mesh mesh;
        mesh.name = "grid";
        Primitive p;
        for (const auto& q : positions) p.mesh.add_vertex(TriMesh::Point(q.x, q.y, q.z));
        const int n = kQuads + 1;
        for (int y = 0; y < kQuads; ++y)
            for (int x = 0; x < kQuads; ++x) {
                auto v = [&](int dx, int dy) { return OpenMesh::VertexHandle((y + dy) * n + x + dx); };
                p.mesh.add_face(v(0, 0), v(1, 0), v(0, 1));
                p.mesh.add_face(v(1, 0), v(1, 1), v(0, 1));
            }
        p.rebuildTriangleList();
        p.mesh.request_vertex_normals();
        p.mesh.update_normals();
        p.hasNormals = true;
        auto& pigment = p.painted.ensure(ControlMap::Pigment, p.mesh.n_vertices());
        for (size_t i = 0; i < pigment.size(); ++i)
            pigment[i] = glm::vec3(static_cast<float>(i % 97) / 97.0f, 0.0f, -0.5f);
        mesh.primitives.push_back(std::move(p));
        s.meshes.push_back(std::move(mesh));
        Node node;
        node.mesh = 0;
        s.nodes.push_back(node);
        s.roots = {0};
        const std::string file = (std::filesystem::temp_directory_path() / "easel_bench_grid.glb").string();
        saveScene(s, file);
        return file;
    }();
    return path;
}

struct Result {
    double seconds = 0;
    long peakKiB = 0;
};
Result loadResult, parseResult;
double fileMiB = 0;

// Peak resident memory that one run adds, measured in a forked child whose free heap was trimmed first (the
// benchmark process's allocator keeps freed pages, which would hide the peak of every later run).
template <typename F> long childPeakKiB(F run) {
    int fds[2];
    if (pipe(fds) != 0) return -1;
    pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        malloc_trim(0); // give inherited free heap pages back, so the run's allocations show in the peak
        resetPeak();
        const long before = statusKiB("VmRSS:");
        run(sceneFile());
        long peak = statusKiB("VmHWM:") - before;
        if (write(fds[1], &peak, sizeof peak) != static_cast<ssize_t>(sizeof peak)) _exit(1);
        _exit(0);
    }
    close(fds[1]);
    long peak = -1;
    if (read(fds[0], &peak, sizeof peak) != static_cast<ssize_t>(sizeof peak)) peak = -1;
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return peak;
}

template <typename F> void measure(benchmark::State& state, Result& result, F run) {
    const std::string& file = sceneFile();
    fileMiB = static_cast<double>(std::filesystem::file_size(file)) / (1024.0 * 1024.0);
    double total = 0;
    size_t n = 0;
    for (auto _ : state) {
        auto t0 = std::chrono::steady_clock::now();
        run(file);
        total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++n;
    }
    result = {total / static_cast<double>(n), childPeakKiB(run)};
    state.counters["peak_MiB"] = static_cast<double>(result.peakKiB) / 1024.0;
    state.counters["triangles"] = 2.0 * kQuads * kQuads;
}

void BM_LoadScene(benchmark::State& state) {
    measure(state, loadResult, [](const std::string& file) {
        Scene s = loadScene(file);
        if (s.triangleCount() != 2u * kQuads * kQuads) throw std::runtime_error("wrong triangle count");
        benchmark::DoNotOptimize(s);
    });
}

void BM_TinygltfParseOnly(benchmark::State& state) {
    measure(state, parseResult, [](const std::string& file) {
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(&keepEncodedImage, nullptr);
        tinygltf::Model model;
        std::string err, warn;
        if (!loader.LoadBinaryFromFile(&model, &err, &warn, file)) throw std::runtime_error(err);
        benchmark::DoNotOptimize(model);
    });
}

BENCHMARK(BM_TinygltfParseOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_LoadScene)->Unit(benchmark::kMillisecond)->MinTime(2.0);

struct Report {
    ~Report() {
        if (loadResult.seconds <= 0 || parseResult.seconds <= 0) return;
        std::printf("\n%d triangles, GLB of %.1f MiB\n", 2 * kQuads * kQuads, fileMiB);
        std::printf("tinygltf parse only : %8.2f ms, peak +%.1f MiB\n", parseResult.seconds * 1e3,
                    parseResult.peakKiB / 1024.0);
        std::printf("easel loadScene     : %8.2f ms, peak +%.1f MiB\n", loadResult.seconds * 1e3,
                    loadResult.peakKiB / 1024.0);
        std::printf("ratio load/parse    : %8.2f x time, %.2f x peak memory\n",
                    loadResult.seconds / parseResult.seconds,
                    static_cast<double>(loadResult.peakKiB) /
                        static_cast<double>(std::max(1L, parseResult.peakKiB)));
    }
} report;

} // namespace
