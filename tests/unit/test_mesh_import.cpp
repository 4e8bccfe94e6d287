// OBJ, PLY, OFF and STL through Easel's own readers (mesh_readers.h): the assimp samples load with the
// triangle counts OpenMesh's readers gave, polygons are fanned, no non-manifold triangle is lost, bad files
// fail with one message.
#include "gltf_test_support.h"
#include "io/scene_io.h"

#include <filesystem>

using namespace easel;
using namespace easel::test;
namespace fs = std::filesystem;

namespace {
const std::string kModels = "/usr/share/assimp/models";

} // namespace

TEST(MeshImport, AssimpSamplesLoad) {
    if (!fs::exists(kModels)) GTEST_SKIP() << "assimp-testmodels not installed";
    const std::vector<std::pair<std::string, size_t>> files = {
        {"OBJ/box.obj", 12},
        {"OBJ/spider.obj", 1368},
        {"OBJ/WusonOBJ.obj", 3732},
        {"OBJ/cube_with_vertexcolors.obj", 12},
        {"OBJ/concave_polygon.obj", 62},
        {"PLY/cube.ply", 12},
        {"PLY/cube_binary.ply", 12},
        {"PLY/Wuson.ply", 3732},
        {"PLY/float-color.ply", 1},
        {"OFF/Cube.off", 12},
        {"OFF/Wuson.off", 3732},
        {"STL/Spider_ascii.stl", 1312},
        {"STL/Spider_binary.stl", 1312},
        {"STL/Wuson.stl", 3732},
        {"STL/sphereWithHole.stl", 285},
        {"STL/3DSMaxExport.STL", 2000},
        {"STL/triangle_with_two_solids.stl", 2},
    };
    for (const auto& [rel, triangles] : files) {
        SCOPED_TRACE(rel);
        Scene s;
        ASSERT_NO_THROW(s = loadScene(kModels + "/" + rel));
        EXPECT_EQ(s.triangleCount(), triangles);
        ASSERT_EQ(s.nodes.size(), 1u);
        EXPECT_EQ(s.roots, std::vector<int>{0});
        const Primitive& p = s.meshes[0].primitives[0];
        EXPECT_EQ(p.mesh.n_faces(), p.triangleCount());
    }
    // The ASCII and binary spiders are the same mesh.
    Scene a = loadScene(kModels + "/STL/Spider_ascii.stl"), b = loadScene(kModels + "/STL/Spider_binary.stl");
    EXPECT_EQ(a.meshes[0].primitives[0].sourceTriangles, b.meshes[0].primitives[0].sourceTriangles);
    // Vertex colours arrive.
    Scene colours = loadScene(kModels + "/OBJ/cube_with_vertexcolors.obj");
    EXPECT_TRUE(colours.meshes[0].primitives[0].hasColors);
}

TEST(MeshImport, BrokenSamplesFailCleanly) {
    if (!fs::exists(kModels)) GTEST_SKIP() << "assimp-testmodels not installed";
    for (std::string rel : {"OFF/invalid.off", "PLY/pond.0.ply", "OBJ/box_UTF16BE.obj"}) {
        std::string err = loadError(kModels + "/" + rel);
        EXPECT_EQ(err.rfind(kModels + "/" + rel + ": ", 0), 0u) << err;
    }
}

TEST(MeshImport, NonManifoldObjKeepsAllTriangles) {
    const std::string dir = tempDir("mesh");
    // Three triangles on the edge 1-2 and a quad that gets fanned into two.
    std::ofstream(dir + "/fin.obj")
        << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 5 0 0\nv 6 0 0\nv 6 1 0\nv 5 1 0\n"
           "f 1 2 3\nf 2 4 3\nf 2 3 5\nf 6 7 8 9\n";
    Scene s = loadScene(dir + "/fin.obj");
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.triangleCount(), 5u);
    EXPECT_EQ(p.mesh.n_faces(), 5u);
    EXPECT_EQ(p.sourceVertexCount, 9u);
    saveScene(s, dir + "/fin.glb");
    Scene again = loadScene(dir + "/fin.glb");
    EXPECT_EQ(again.meshes[0].primitives[0].sourceTriangles, p.sourceTriangles);
    EXPECT_EQ(again.meshes[0].primitives[0].sourceVertexCount, 9u);

    std::ofstream(dir + "/bad.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
    std::string err = loadError(dir + "/bad.obj");
    EXPECT_FALSE(err.empty());
    EXPECT_EQ(err.rfind(dir + "/bad.obj: ", 0), 0u) << err;
    EXPECT_NE(loadError(dir + "/missing.stl").find("file not found"), std::string::npos);
    std::ofstream(dir + "/empty.ply").close();
    EXPECT_NE(loadError(dir + "/empty.ply").find("empty"), std::string::npos);
    fs::remove_all(dir);
}
