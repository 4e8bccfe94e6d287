// Every input a fuzz harness (tests/fuzz) or a hostile-file run found to crash, hang or throw a raw library
// error lives in tests/data/regression/<parser>/ and goes through the same entry point here on every run:
// it must load or be refused with a std::runtime_error that names the input, never crash or throw anything
// else. Folder names are the harnesses': gltf_json, glb, obj, ply, off, stl, easel_extension,
// style_preset, material_preset, script.
#include "edit/script.h"
#include "gltf_test_support.h"
#include "io/gltf/easel_extension.h"
#include "io/mesh/mesh_import.h"
#include "io/preset/preset_file.h"
#include "io/scene_io.h"
#include "scene/primitives.h"

#include <nlohmann/json.hpp>

#include <chrono>

using namespace easel;
using namespace easel::test;
namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(EASEL_TEST_DATA) / "regression";

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs `f`; a std::runtime_error is a clean refusal and must start with `source`; any other exception fails.
template <class F> void cleanOutcome(const std::string& source, F&& f) {
    try {
        f();
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(source, 0), 0u)
            << "refusal does not name the input: " << e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not a clean refusal: " << e.what();
    }
}

// A file scene: copied into a private folder under the extension its parser reads (relative URIs then find
// nothing of the repository's).
void runScene(const fs::path& file, const std::string& ext, const std::string& dir) {
    const std::string path = dir + "/input" + ext;
    fs::copy_file(file, path, fs::copy_options::overwrite_existing);
    cleanOutcome(path, [&] { loadScene(path); });
}

void runExtension(const std::string& text) {
    nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return;
    // The extension readers name the input by the JSON pointer they are given: every refusal starts with it.
    cleanOutcome("/extensions/EASEL_stylization", [&] {
        if (doc.contains("scene")) {
            Scene s;
            readSceneExtension(doc["scene"], "/extensions/EASEL_stylization", s);
        }
    });
    for (const char* key : {"materials", "nodes", "primitives"}) {
        if (!doc.contains(key) || !doc[key].is_array()) continue;
        for (const auto& j : doc[key]) {
            const std::string ptr = std::string("/") + key;
            cleanOutcome(ptr, [&] {
                if (std::string(key) == "materials") {
                    Material m;
                    readMaterialExtension(j, ptr, 2, m);
                } else if (std::string(key) == "nodes") {
                    Node n;
                    readNodeExtension(j, ptr, n);
                } else {
                    readPrimitiveExtension(j, ptr);
                }
            });
        }
    }
}

} // namespace

TEST(RegressionCorpus, EveryInputLoadsOrIsRefusedCleanly) {
    ASSERT_TRUE(fs::is_directory(kCorpus)) << kCorpus;
    const std::string dir = tempDir("regression");
    size_t files = 0;
    for (const auto& parserDir : fs::directory_iterator(kCorpus)) {
        if (!parserDir.is_directory()) continue;
        const std::string parser = parserDir.path().filename().string();
        for (const auto& entry : fs::directory_iterator(parserDir.path())) {
            if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
            SCOPED_TRACE(entry.path().string());
            ++files;
            const auto start = std::chrono::steady_clock::now();
            const std::string text = readAll(entry.path());
            if (parser == "gltf_json")
                runScene(entry.path(), ".gltf", dir);
            else if (parser == "glb")
                runScene(entry.path(), ".glb", dir);
            else if (parser == "obj" || parser == "ply" || parser == "off" || parser == "stl")
                runScene(entry.path(), "." + parser, dir);
            else if (parser == "easel_extension")
                runExtension(text);
            else if (parser == "style_preset")
                cleanOutcome("p.json", [&] {
                    auto r = parseStylePreset(text, "p.json", dir);
                    if (r.ok()) {
                        Stylization s;
                        applyStylePreset(*r.preset, s);
                    } else {
                        EXPECT_EQ(r.error.rfind("p.json", 0), 0u) << r.error;
                    }
                });
            else if (parser == "material_preset")
                cleanOutcome("m.json", [&] {
                    auto r = parseMaterialPreset(text, "m.json", dir);
                    if (r.ok()) {
                        Material m;
                        std::vector<Texture> textures;
                        applyMaterialPreset(*r.preset, m, textures);
                    } else {
                        EXPECT_EQ(r.error.rfind("m.json", 0), 0u) << r.error;
                    }
                });
            else if (parser == "script")
                // A script names the failing line: runText reports every problem in its result
                // ("line N: <op>: <problem>") and throws nothing.
                cleanOutcome("line ", [&] {
                    Scene scene = makeDemoScene();
                    Editor editor(scene);
                    ScriptRunner runner(editor);
                    const ScriptResult r = runner.runText(text);
                    if (!r.ok) {
                        EXPECT_EQ(r.error.rfind("line ", 0), 0u) << r.error;
                    }
                });
            else
                ADD_FAILURE() << "unknown parser folder " << parser;
            // A hang the fuzzer found must now end quickly.
            EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
        }
    }
    EXPECT_GT(files, 0u);
    fs::remove_all(dir);
}
