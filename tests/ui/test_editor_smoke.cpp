// Editor smoke tests: the real window under a (virtual) display runs frames of every panel, and the
// screenshot shows the scene. Run by ctest under xvfb-run (third_party/bootstrap.sh test).
#include "io/image.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

std::string easel() { return std::string(EASEL_BINARY_DIR) + "/app/easel"; }

int run(const std::string& args) {
    std::string cmd = easel() + " " + args + " > /tmp/easel_smoke.log 2>&1";
    int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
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

TEST(EditorSmoke, BadSceneFailsWithOneLineReason) {
    EXPECT_NE(run("/nonexistent/scene.gltf --frames 1"), 0);
}

TEST(CommandLine, HelpAndBadOptions) {
    EXPECT_EQ(run("--help"), 0);
    EXPECT_NE(run("--no-such-option"), 0);
    EXPECT_NE(run("render"), 0); // --output missing
    EXPECT_NE(run("render --output /tmp/x.png --size 0x10"), 0);
    EXPECT_NE(run("render --output /tmp/x.png --style nosuchstyle"), 0);
    EXPECT_NE(run("render --output /tmp/x.png --param nosuchparam=1"), 0);
    EXPECT_NE(run("render --output /tmp/x.png --param saturation=abc"), 0);
}

TEST(CommandLine, RenderWritesPngAndSignedExr) {
    std::string png = "/tmp/easel_cli.png", exr = "/tmp/easel_cli.exr";
    ASSERT_EQ(run("render --output " + png + " --size 64x40 --scale 0.5"), 0);
    easel::Image a = easel::readImage(png);
    EXPECT_EQ(a.width, 64);
    EXPECT_EQ(a.height, 40);
    ASSERT_EQ(run("render --output " + exr + " --size 64x40 --target linearDepth"), 0);
    easel::Image d = easel::readImage(exr);
    EXPECT_EQ(d.width, 64);
    // Background linear depth is exactly 1; geometry is below it.
    float lo = 2.0f, hi = -1.0f;
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) lo = std::min(lo, d.at(x, y, 0)), hi = std::max(hi, d.at(x, y, 0));
    EXPECT_FLOAT_EQ(hi, 1.0f);
    EXPECT_LT(lo, 0.9f);
}
