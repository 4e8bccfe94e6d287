// Confinement (io/files.h, confinePath): every path a file names is resolved against that file's own folder
// and used only inside it, Easel's shipped data or a folder the user trusts (--asset-path,
// EASEL_ASSET_PATH). Here: the helper itself and a scene's paper height map.
#include "gltf_test_support.h"
#include "io/files.h"
#include "io/scene_io.h"
#include "scene/primitives.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace easel;
namespace fs = std::filesystem;

namespace {

std::string paperOf(const Scene& s) {
    auto it = s.stylization.params.find("substrateTexture");
    if (it == s.stylization.params.end()) return "";
    return std::get<std::string>(it->second);
}

bool warned(const Scene& s, const std::string& fragment) {
    for (const auto& w : s.warnings)
        if (w.find(fragment) != std::string::npos) return true;
    return false;
}

} // namespace

TEST(ConfinePath, InsideIsAComponentPrefixNotAStringPrefix) {
    const fs::path root = test::tempDir("confine_prefix");
    fs::create_directories(root / "b");
    fs::create_directories(root / "bc");
    EXPECT_TRUE(insideFolder((root / "b" / "x.png").string(), (root / "b").string()));
    EXPECT_FALSE(insideFolder((root / "bc" / "x.png").string(), (root / "b").string()));
    EXPECT_FALSE(insideFolder((root / "b" / ".." / "bc" / "x.png").string(), (root / "b").string()));
    EXPECT_FALSE(insideFolder((root / "b").string(), (root / "b").string()))
        << "the folder itself is no file";
}

TEST(ConfinePath, RelativeAbsoluteAndSymlinkedPaths) {
    const fs::path root = test::tempDir("confine_paths");
    const fs::path folder = root / "scene", outside = root / "outside";
    fs::create_directories(folder / "tex");
    fs::create_directories(outside);
    std::ofstream(folder / "tex" / "p.png") << "x";
    std::ofstream(outside / "p.png") << "x";

    ConfinedPath in = confinePath("tex/p.png", folder.string(), "the scene's folder");
    EXPECT_TRUE(in.ok()) << in.reason;
    EXPECT_EQ(in.path, fs::weakly_canonical(folder / "tex" / "p.png").string());
    EXPECT_TRUE(confinePath((folder / "tex" / "p.png").string(), folder.string(), "x").ok())
        << "an absolute path inside the folder is fine";

    ConfinedPath up = confinePath("../outside/p.png", folder.string(), "the scene's folder");
    EXPECT_FALSE(up.ok());
    EXPECT_NE(up.reason.find("'../outside/p.png' resolves to " +
                             fs::weakly_canonical(outside / "p.png").string() +
                             ", outside the scene's folder"),
              std::string::npos)
        << up.reason;
    EXPECT_NE(up.reason.find("--asset-path"), std::string::npos) << up.reason;
    EXPECT_FALSE(confinePath("/etc/passwd", folder.string(), "the scene's folder").ok());
    EXPECT_FALSE(confinePath("", folder.string(), "the scene's folder").ok());

    // A link inside the folder that points outside it is outside.
    fs::create_symlink(outside / "p.png", folder / "link.png");
    EXPECT_FALSE(confinePath("link.png", folder.string(), "the scene's folder").ok());
}

TEST(ConfinePath, TrustedFoldersAreAllowed) {
    const fs::path root = test::tempDir("confine_trusted");
    fs::create_directories(root / "scene");
    fs::create_directories(root / "library");
    std::ofstream(root / "library" / "paper.png") << "x";
    const std::string lib = (root / "library" / "paper.png").string();
    EXPECT_FALSE(confinePath(lib, (root / "scene").string(), "the scene's folder").ok());
    trustFolder((root / "library").string());
    EXPECT_TRUE(confinePath(lib, (root / "scene").string(), "the scene's folder").ok());
    // The shipped presets are always readable.
    const std::string shipped = std::string(EASEL_SOURCE_DIR) + "/presets/styles";
    EXPECT_TRUE(confinePath(shipped + "/x.png", (root / "scene").string(), "the scene's folder").ok());
}

TEST(ScenePaths, APaperOutsideTheScenesFolderIsDroppedWithAWarning) {
    const fs::path root = test::tempDir("scene_paper");
    fs::create_directories(root / "shot");
    fs::create_directories(root / "elsewhere");
    std::ofstream(root / "shot" / "paper.png") << "x";
    std::ofstream(root / "elsewhere" / "paper.png") << "x";
    Scene s = makeDemoScene();

    s.stylization.params["substrateTexture"] = std::string("paper.png");
    saveScene(s, (root / "shot" / "inside.gltf").string());
    Scene inside = loadScene((root / "shot" / "inside.gltf").string());
    EXPECT_EQ(paperOf(inside), fs::weakly_canonical(root / "shot" / "paper.png").string())
        << "a relative paper is the scene folder's, not the working directory's";

    s.stylization.params["substrateTexture"] = std::string("../elsewhere/paper.png");
    saveScene(s, (root / "shot" / "escape.gltf").string());
    Scene escape = loadScene((root / "shot" / "escape.gltf").string());
    EXPECT_EQ(paperOf(escape), "");
    EXPECT_TRUE(warned(escape,
                       "/extensions/EASEL_stylization/params/substrateTexture: '../elsewhere/paper.png' "
                       "resolves to"));
    EXPECT_TRUE(warned(escape, "the procedural paper is used"));

    s.stylization.params["substrateTexture"] = std::string("/etc/passwd");
    saveScene(s, (root / "shot" / "absolute.gltf").string());
    EXPECT_EQ(paperOf(loadScene((root / "shot" / "absolute.gltf").string())), "");
}
