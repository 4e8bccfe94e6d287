// Shader library: includes, variants keyed by defines, hot reload, and a broken shader that keeps the last
// good program while reporting file:line.
#include "gpu/shader_library.h"
#include "gpu_fixture.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace easel;
namespace fs = std::filesystem;

class ShaderLibraryTest : public easel::testing::GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        root = fs::temp_directory_path() / ("easel_shaders_" + std::to_string(::getpid()));
        fs::remove_all(root);
        fs::create_directories(root / "lib");
        write("fs.vert", "void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n");
        write("lib/colour.glsl", "vec4 colour() { return vec4(COLOUR_VALUE); }\n");
        write("pass.frag",
              "#ifndef COLOUR_VALUE\n#define COLOUR_VALUE 0.5\n#endif\n#include \"lib/colour.glsl\"\n"
              "out vec4 o;\nvoid main() { o = colour(); }\n");
    }
    void TearDown() override {
        fs::remove_all(root);
        GpuTest::TearDown();
    }
    void write(const std::string& name, const std::string& text) {
        std::ofstream(root / name) << text;
        // Make sure the modification time moves even on coarse file systems.
        auto t = fs::last_write_time(root / name);
        fs::last_write_time(root / name, t + std::chrono::seconds(++bump));
    }
    fs::path root;
    int bump = 0;
};

TEST_F(ShaderLibraryTest, VariantsAreCachedByDefines) {
    gpu::ShaderLibrary lib(root);
    const gpu::Program* a = lib.program("fs.vert", "pass.frag");
    const gpu::Program* b = lib.program("fs.vert", "pass.frag", {"COLOUR_VALUE=1.0"});
    const gpu::Program* a2 = lib.program("fs.vert", "pass.frag");
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(a, a2);
    EXPECT_NE(a->id(), b->id());
    EXPECT_EQ(lib.variantCount(), 2u);
    EXPECT_EQ(lib.compileCount(), 2u);
    EXPECT_TRUE(lib.diagnostics().empty());
}

TEST_F(ShaderLibraryTest, BrokenEditKeepsLastGoodProgramAndReportsFileAndLine) {
    gpu::ShaderLibrary lib(root);
    const gpu::Program* p = lib.program("fs.vert", "pass.frag");
    ASSERT_NE(p, nullptr);
    GLuint good = p->id();
    // Break the included file on its second line.
    auto before = fs::last_write_time(root / "lib/colour.glsl");
    write("lib/colour.glsl", "vec4 colour() {\n  return vec4(COLOUR_VALUE) +* ;\n}\n");
    ASSERT_NE(before, fs::last_write_time(root / "lib/colour.glsl"));
    int reloaded = lib.reloadChanged();
    EXPECT_EQ(reloaded, 1); // rebuilt, and failed
    const gpu::Program* after = lib.program("fs.vert", "pass.frag");
    ASSERT_NE(after, nullptr);
    EXPECT_EQ(after->id(), good); // the last good program keeps running
    ASSERT_EQ(lib.diagnostics().size(), 1u);
    EXPECT_NE(lib.diagnostics()[0].log.find("lib/colour.glsl:2"), std::string::npos)
        << lib.diagnostics()[0].log;
    // Fixing it reloads and clears the diagnostic.
    write("lib/colour.glsl", "vec4 colour() { return vec4(0.25); }\n");
    EXPECT_EQ(lib.reloadChanged(), 1);
    EXPECT_TRUE(lib.diagnostics().empty());
    EXPECT_NE(lib.program("fs.vert", "pass.frag")->id(), good);
}

TEST_F(ShaderLibraryTest, MissingIncludeAndRecursionAreReported) {
    write("missing.frag", "#include \"nope.glsl\"\nout vec4 o; void main() { o = vec4(1); }\n");
    write("loop.frag", "#include \"loop.frag\"\n");
    gpu::ShaderLibrary lib(root);
    EXPECT_EQ(lib.program("fs.vert", "missing.frag"), nullptr);
    EXPECT_EQ(lib.program("fs.vert", "loop.frag"), nullptr);
    ASSERT_EQ(lib.diagnostics().size(), 2u);
    EXPECT_NE(lib.diagnostics()[0].log.find("missing.frag:1"), std::string::npos);
    EXPECT_NE(lib.diagnostics()[1].log.find("recursive"), std::string::npos);
    EXPECT_EQ(lib.variantCount(), 0u); // nothing compiled
    // Nothing changed on disk: nothing is built again (the editor checks twice a second).
    EXPECT_EQ(lib.reloadChanged(), 0);
    EXPECT_EQ(lib.reloadChanged(), 0);
    // Fixing the file with the missing include builds that variant.
    write("missing.frag", "out vec4 o; void main() { o = vec4(1); }\n");
    EXPECT_EQ(lib.reloadChanged(), 1);
    EXPECT_NE(lib.program("fs.vert", "missing.frag"), nullptr);
    EXPECT_EQ(lib.variantCount(), 1u);
    ASSERT_EQ(lib.diagnostics().size(), 1u);
    EXPECT_NE(lib.diagnostics()[0].log.find("recursive"), std::string::npos);
}
