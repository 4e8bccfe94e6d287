// Editor smoke tests: the real window under a (virtual) display runs frames of every panel, and the
// screenshot shows the scene. Run by ctest under xvfb-run (third_party/bootstrap.sh test).
#include "editor_script.h"
#include "io/image.h"
#include "io/scene_io.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

using easel::testing::failedWithOneLine;

namespace {

std::string easel() {
    return std::string(EASEL_BINARY_DIR) + "/app/easel";
}

// The log of this test's run: one file per test, since ctest runs the cases of this file in parallel.
std::string logPath() {
    return (std::filesystem::temp_directory_path() /
            ("easel_smoke_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
             ".log"))
        .string();
}

// Runs easel with `args`, its output in logPath(). Returns the exit status (a crash: 128 + the signal).
int run(const std::string& args) {
    std::string cmd = easel() + " " + args + " > " + logPath() + " 2>&1";
    return easel::testing::shellStatus(std::system(cmd.c_str()));
}

} // namespace

TEST(EditorSmoke, ScreenshotShowsTheDemoScene) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor smoke tests need a display (xvfb-run)";
    std::string shot = (std::filesystem::temp_directory_path() / "easel_smoke.png").string();
    std::filesystem::remove(shot);
    ASSERT_EQ(run("--frames 5 --screenshot " + shot), 0);
    easel::Image img = easel::readImage(shot);
    ASSERT_GT(img.width, 600);
    ASSERT_GT(img.height, 400);
    // The viewport (between the 300 px left and 360 px right panels) shows the scene: many distinct colours
    // and strongly saturated pixels (the red sphere, the blue torus), not an empty grey panel.
    int saturated = 0, samples = 0;
    for (int y = img.height / 4; y < img.height * 3 / 4; y += 2)
        for (int x = 320; x < img.width - 380; x += 2) {
            float r = img.at(x, y, 0), g = img.at(x, y, 1), b = img.at(x, y, 2);
            float mx = std::max(r, std::max(g, b)), mn = std::min(r, std::min(g, b));
            saturated += (mx - mn) > 0.3f;
            ++samples;
        }
    EXPECT_GT(saturated, samples / 50) << "saturated " << saturated << " of " << samples;
}

// The editor refuses a missing scene: status 1 (not a crash) and one line naming the file and the problem.
TEST(EditorSmoke, BadSceneFailsWithOneLineReason) {
    EXPECT_TRUE(failedWithOneLine(run("/nonexistent/scene.gltf --frames 1"), logPath(),
                                  {"easel: /nonexistent/scene.gltf: file not found"}));
}

// Each bad option: status 1 (not a crash) and one line naming the option and what is wrong with it.
TEST(CommandLine, HelpAndBadOptions) {
    EXPECT_EQ(run("--help"), 0);
    EXPECT_TRUE(failedWithOneLine(run("--no-such-option"), logPath(), {"unknown option '--no-such-option'"}));
    EXPECT_TRUE(failedWithOneLine(run("render"), logPath(), {"render: --output PATH is required"}));
    EXPECT_TRUE(failedWithOneLine(run("render --output /tmp/x.png --size 0x10"), logPath(),
                                  {"--size: expected a whole number from 1 to 16384, got '0'"}));
    EXPECT_TRUE(failedWithOneLine(run("render --output /tmp/x.png --style nosuchstyle"), logPath(),
                                  {"--style: unknown style 'nosuchstyle'", "(known: "}));
    EXPECT_TRUE(failedWithOneLine(run("render --output /tmp/x.png --param nosuchparam=1"), logPath(),
                                  {"--param: style '", "has no parameter 'nosuchparam'"}));
    EXPECT_TRUE(failedWithOneLine(run("render --output /tmp/x.png --param saturation=abc"), logPath(),
                                  {"--param: parameter 'saturation' expects a number, got 'abc'"}));
}

TEST(CommandLine, MaterialPresetChangesTheRender) {
    std::string a = "/tmp/easel_mat_default.png", b = "/tmp/easel_mat_glossy.png";
    std::string presets = std::string(EASEL_SOURCE_DIR) + "/presets/materials/";
    ASSERT_EQ(run("render --output " + a + " --size 64x40 --style framework"), 0);
    ASSERT_EQ(run("render --output " + b + " --size 64x40 --style framework --material-preset " + presets +
                  "glossy.json"),
              0);
    easel::Image ia = easel::readImage(a), ib = easel::readImage(b);
    double diff = 0.0;
    for (size_t i = 0; i < ia.pixels.size(); ++i) diff += std::abs(ia.pixels[i] - ib.pixels[i]);
    EXPECT_GT(diff / static_cast<double>(ia.pixels.size()), 1e-3);
    EXPECT_TRUE(failedWithOneLine(run("render --output " + b + " --material-preset /nonexistent.json"),
                                  logPath(), {"--material-preset: /nonexistent.json: file not found"}));
}

TEST(CommandLine, RenderWritesPngAndSignedExr) {
    std::string png = "/tmp/easel_cli.png", exr = "/tmp/easel_cli.exr";
    ASSERT_EQ(run("render --output " + png + " --size 64x40 --scale 0.5"), 0);
    easel::Image a = easel::readImage(png);
    EXPECT_EQ(a.width, 64);
    EXPECT_EQ(a.height, 40);
    // The scene's own settings: the Final quality level (the default) may render internal targets larger.
    ASSERT_EQ(run("render --output " + exr + " --size 64x40 --target linearDepth --quality none"), 0);
    easel::Image d = easel::readImage(exr);
    EXPECT_EQ(d.width, 64);
    // Background linear depth is exactly 1; geometry is below it.
    float lo = 2.0f, hi = -1.0f;
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) lo = std::min(lo, d.at(x, y, 0)), hi = std::max(hi, d.at(x, y, 0));
    EXPECT_FLOAT_EQ(hi, 1.0f);
    EXPECT_LT(lo, 0.9f);
}

namespace {
double meanLuma(const easel::Image& img) {
    double s = 0.0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            s += 0.2126 * img.at(x, y, 0) + 0.7152 * img.at(x, y, 1) + 0.0722 * img.at(x, y, 2);
    return s / (static_cast<double>(img.width) * img.height);
}
} // namespace

// End to end, in the real window: open the demo, paint pigment density on the sphere with a stroke, save.
// The saved file carries the painted values, and the watercolor render of the sphere is darker than before.
TEST(EditorScript, PaintDensityOnTheSphereSaveAndCompare) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor smoke tests need a display (xvfb-run)";
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / "easel_e2e";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string before = (dir / "before.png").string(), after = (dir / "after.png").string();
    std::string saved = (dir / "painted.glb").string(), script = (dir / "paint.jsonl").string();
    {
        std::ofstream s(script);
        s << "{\"op\":\"style\",\"name\":\"watercolor\"}\n"
          << "{\"op\":\"select\",\"name\":\"Sphere\"}\n"
          << "{\"op\":\"screenshot\",\"path\":\"" << before << "\"}\n"
          << "{\"op\":\"brush\",\"channel\":\"pigment.density\",\"mode\":\"add\",\"radius_px\":80,"
             "\"strength\":1,"
             "\"falloff\":\"constant\"}\n";
        // Sweep the left half of the view: only the selected sphere takes paint.
        for (int row = 0; row < 8; ++row) {
            s << "{\"op\":\"stroke\",\"points\":[";
            for (int i = 0; i <= 10; ++i)
                s << (i ? "," : "") << "[" << 0.1 + 0.05 * i << "," << 0.25 + 0.06 * row << "]";
            s << "]}\n";
        }
        s << "{\"op\":\"save\",\"path\":\"" << saved << "\"}\n"
          << "{\"op\":\"screenshot\",\"path\":\"" << after << "\"}\n"
          << "{\"op\":\"quit\"}\n";
    }
    ASSERT_EQ(run("--script " + script), 0) << "see " << logPath();
    easel::Scene scene = easel::loadScene(saved);
    int sphere = -1;
    for (size_t i = 0; i < scene.nodes.size(); ++i)
        if (scene.nodes[i].name == "Sphere") sphere = scene.nodes[i].mesh;
    ASSERT_GE(sphere, 0);
    const auto& prim = scene.meshes[static_cast<size_t>(sphere)].primitives.at(0);
    ASSERT_TRUE(prim.painted.painted(easel::ControlMap::Pigment));
    int positive = 0;
    for (const auto& v : prim.painted.values(easel::ControlMap::Pigment)) positive += v.z > 0.1f;
    EXPECT_GT(positive, 50);
    // Nothing else was painted.
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        if (static_cast<int>(m) == sphere) continue;
        for (const auto& p : scene.meshes[m].primitives) EXPECT_FALSE(p.painted.anyPainted()) << m;
    }
    double l0 = meanLuma(easel::readImage(before)), l1 = meanLuma(easel::readImage(after));
    EXPECT_LT(l1, l0 - 0.002) << "before " << l0 << " after " << l1;
}

TEST(EditorScript, FailingLineIsNamed) {
    std::string script = (std::filesystem::temp_directory_path() / "easel_bad.jsonl").string();
    std::ofstream(script)
        << "{\"op\":\"style\",\"name\":\"watercolor\"}\n{\"op\":\"flood\",\"channel\":\"nope\"}\n";
    EXPECT_NE(run("--script " + script), 0);
    std::ifstream log(logPath());
    std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("easel_bad.jsonl:2:"), std::string::npos) << text; // file:line of the failing command
}
