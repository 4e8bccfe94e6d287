// A plain glTF PBR material (no EASEL_stylization) becomes a painterly one on import: alpha mask with its
// cutoff, blend as transparency, double-sided as flipped back faces. An Easel file keeps its own values.
#include "io/scene_io.h"
#include "scene/primitives.h"
#include "style/material_decl.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace easel;

TEST(GltfPbrToPainterly, PlainMaterialsMapOnImport) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / "easel_pbr_map";
    fs::create_directories(dir);
    Scene s;
    addObject(s, "Leaf", makePlane(1.0f, 1.0f), glm::vec3(0.3f, 0.6f, 0.2f), glm::vec3(0.0f));
    addObject(s, "Glass", makeBox(glm::vec3(1.0f)), glm::vec3(0.8f), glm::vec3(2.0f, 0.0f, 0.0f));
    s.materials[0].alphaMode = AlphaMode::Mask;
    s.materials[0].alphaCutoff = 0.3f;
    s.materials[0].doubleSided = true;
    s.materials[1].alphaMode = AlphaMode::Blend;
    const std::string path = (dir / "plain.gltf").string();
    saveScene(s, path);
    // Make it a file from another tool: no Easel extension anywhere.
    nlohmann::json j;
    std::ifstream(path) >> j;
    j.erase("extensionsUsed");
    j.erase("extensions");
    for (auto& m : j["materials"]) m.erase("extensions");
    for (auto& n : j["nodes"]) n.erase("extensions");
    for (auto& mesh : j["meshes"])
        for (auto& p : mesh["primitives"]) p.erase("extensions");
    std::ofstream(path) << j.dump();

    Scene loaded = loadScene(path);
    ASSERT_EQ(loaded.materials.size(), 2u);
    const ParamSet& decl = painterlyParams();
    const Material& leaf = loaded.materials[0];
    EXPECT_TRUE(paramBool(leaf.painterly, *decl.find(painterly::kAlphaMask)));
    EXPECT_NEAR(paramNumber(leaf.painterly, *decl.find(painterly::kAlphaMaskCutoff)), 0.3, 1e-6);
    EXPECT_TRUE(paramBool(leaf.painterly, *decl.find(painterly::kFlipBackFaces)));
    const Material& glass = loaded.materials[1];
    EXPECT_TRUE(paramBool(glass.painterly, *decl.find(painterly::kTransparent)));
    EXPECT_FALSE(paramBool(glass.painterly, *decl.find(painterly::kFlipBackFaces)));

    // Easel's own file: its painterly values win (an artist may have switched the mask off).
    Scene edited = loaded;
    edited.materials[0].painterly[painterly::kAlphaMask] = false;
    const std::string easelPath = (dir / "easel.glb").string();
    saveScene(edited, easelPath);
    Scene again = loadScene(easelPath);
    EXPECT_FALSE(paramBool(again.materials[0].painterly, *decl.find(painterly::kAlphaMask)));
}
