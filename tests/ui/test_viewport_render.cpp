// The editor's viewport is the final render: the viewport's pixels as the window shows them (a script
// screenshot of the viewport region, under Xvfb) equal `easel render` of the same scene at the viewport's
// pixel size, with the same camera, time and quality, within 1/255 per channel.
#include "editor_script.h"
#include "io/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace easel::testing;

namespace {

int shell(const std::string& cmd) {
    int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

int runRender(const fs::path& dir, const std::string& args) {
    return shell(easelBinary() + " render " + args + " > " + (dir / "render.log").string() + " 2>&1");
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Difference {
    int maxLevels = 0;       // the largest difference of a colour channel, in 1/255 steps
    size_t overOne = 0;      // channels that differ by more than 1/255
    double meanLevels = 0.0; // the mean difference, in 1/255 steps
};

Difference compareRgb(const easel::Image& a, const easel::Image& b) {
    Difference d;
    size_t n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const int la = static_cast<int>(std::lround(a.at(x, y, c) * 255.0f));
                const int lb = static_cast<int>(std::lround(b.at(x, y, c) * 255.0f));
                const int e = std::abs(la - lb);
                d.maxLevels = std::max(d.maxLevels, e);
                d.overOne += e > 1;
                d.meanLevels += e;
                ++n;
            }
    d.meanLevels /= static_cast<double>(std::max<size_t>(n, 1));
    return d;
}

// The viewport screenshot after `setup` (script lines), and the render of `renderScene` with `renderArgs`
// at the screenshot's size: they must agree within 1/255 per channel. Returns the viewport image.
easel::Image expectViewportEqualsRender(const std::string& name, const std::string& setup,
                                        const std::string& renderScene, const std::string& renderArgs) {
    const fs::path dir = freshDir(name);
    const fs::path shot = dir / "viewport.png", still = dir / "render.png";
    EXPECT_EQ(runScript(dir, setup + "{\"op\":\"screenshot\",\"path\":\"" + shot.string() +
                                 "\",\"region\":\"viewport\"}\n{\"op\":\"quit\"}\n"),
              0)
        << slurp(dir / "log.txt");
    if (!fs::exists(shot)) return {};
    const easel::Image viewport = easel::readImage(shot.string());
    EXPECT_GT(viewport.width, 400);
    EXPECT_GT(viewport.height, 300);
    const std::string size =
        " --size " + std::to_string(viewport.width) + "x" + std::to_string(viewport.height);
    EXPECT_EQ(runRender(dir, renderScene + " --output " + still.string() + size + " " + renderArgs), 0)
        << slurp(dir / "render.log");
    if (!fs::exists(still)) return {};
    const easel::Image render = easel::readImage(still.string());
    EXPECT_EQ(render.width, viewport.width);
    EXPECT_EQ(render.height, viewport.height);
    if (render.width != viewport.width || render.height != viewport.height) return {};
    const Difference d = compareRgb(viewport, render);
    ::testing::Test::RecordProperty("maxLevels", d.maxLevels);
    std::printf("%s: %dx%d, max difference %d/255, mean %.4f/255, %zu channels over 1/255\n", name.c_str(),
                viewport.width, viewport.height, d.maxLevels, d.meanLevels, d.overOne);
    EXPECT_LE(d.maxLevels, 1) << d.overOne << " channels differ by more than 1/255 (mean " << d.meanLevels
                              << "/255); see " << shot << " and " << still;
    return viewport;
}

} // namespace

// The demo scene through the editor camera (it frames the scene as `easel render` does for a scene
// without a camera), with the scene's own settings on both sides.
TEST(ViewportRender, SceneSettingsEqualTheHeadlessRender) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the viewport test needs a display (xvfb-run)";
    expectViewportEqualsRender("easel_viewport_scene", "{\"op\":\"quality\",\"level\":\"scene\"}\n", "",
                               "--quality none");
}

// A measured quality level (render scale 0.5: the output is resampled to the viewport on both sides), a
// parameter animated by keys and a time between the keys.
TEST(ViewportRender, QualityLevelAndKeyedTimeEqualTheHeadlessRender) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the viewport test needs a display (xvfb-run)";
    const fs::path dir = freshDir("easel_viewport_keyed_scene");
    // Saved by the script beside itself (a script writes only in its own folder): expectViewportEqualsRender
    // runs it in a fresh "easel_viewport_keyed".
    const std::string keyed = (fs::temp_directory_path() / "easel_viewport_keyed" / "keyed.gltf").string();
    const std::string setup = "{\"op\":\"frame\",\"frame\":0}\n"
                              "{\"op\":\"param\",\"name\":\"saturation\",\"value\":0.2}\n"
                              "{\"op\":\"key\",\"what\":\"param\",\"name\":\"saturation\"}\n"
                              "{\"op\":\"frame\",\"frame\":10}\n"
                              "{\"op\":\"param\",\"name\":\"saturation\",\"value\":1.8}\n"
                              "{\"op\":\"key\",\"what\":\"param\",\"name\":\"saturation\"}\n"
                              "{\"op\":\"save\",\"path\":\"" +
                              keyed +
                              "\"}\n"
                              "{\"op\":\"frame\",\"frame\":4}\n"
                              "{\"op\":\"quality\",\"level\":\"Preview\"}\n";
    const easel::Image at4 =
        expectViewportEqualsRender("easel_viewport_keyed", setup, keyed, "--frames 4 --quality Preview");
    ASSERT_GT(at4.width, 0);
    // The time matters: frame 9 (saturation 1.64 instead of 0.84) is another picture.
    const std::string at9 = (dir / "frame9.png").string();
    ASSERT_EQ(runRender(dir, keyed + " --frames 9 --quality Preview --output " + at9 + " --size " +
                                 std::to_string(at4.width) + "x" + std::to_string(at4.height)),
              0);
    EXPECT_GT(compareRgb(at4, easel::readImage(at9)).meanLevels, 2.0);
}

// View > Camera from view, then F12 (File > Render with its default camera: the viewport's; the Final level,
// which the viewport is set to) and `easel render --camera` of the saved scene: both equal the viewport.
TEST(ViewportRender, ACameraFromTheViewRendersWhatTheViewportShows) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the viewport test needs a display (xvfb-run)";
    // The viewport's size first (the window's layout fixes it).
    const fs::path probe = freshDir("easel_viewport_camera_probe");
    ASSERT_EQ(runScript(probe, "{\"op\":\"screenshot\",\"path\":\"" + (probe / "v.png").string() +
                                   "\",\"region\":\"viewport\"}\n{\"op\":\"quit\"}\n"),
              0);
    const easel::Image size = easel::readImage((probe / "v.png").string());
    ASSERT_GT(size.width, 400);
    const std::string wh = "[" + std::to_string(size.width) + "," + std::to_string(size.height) + "]";

    const fs::path dir = freshDir("easel_viewport_camera");
    const std::string shot = (dir / "viewport.png").string(), f12 = (dir / "f12.png").string(),
                      saved = (dir / "shot.gltf").string();
    // Away from the default framing, then a camera from the view; F12 renders through it.
    ASSERT_EQ(runScript(dir, "{\"op\":\"quality\",\"level\":\"Final\"}\n"
                             "{\"op\":\"orbit\",\"yaw\":0.7,\"pitch\":0.2}\n"
                             "{\"op\":\"camera_from_view\",\"name\":\"Shot\"}\n"
                             "{\"op\":\"screenshot\",\"path\":\"" +
                                 shot + "\",\"region\":\"viewport\"}\n{\"op\":\"render\",\"path\":\"" + f12 +
                                 "\",\"size\":" + wh + "}\n{\"op\":\"save\",\"path\":\"" + saved +
                                 "\"}\n{\"op\":\"quit\"}\n"),
              0)
        << slurp(dir / "log.txt");
    const easel::Image viewport = easel::readImage(shot), gui = easel::readImage(f12);
    ASSERT_EQ(gui.width, viewport.width);
    ASSERT_EQ(gui.height, viewport.height);
    const Difference d = compareRgb(viewport, gui);
    std::printf("camera from view, F12: max difference %d/255, mean %.4f/255\n", d.maxLevels, d.meanLevels);
    EXPECT_LE(d.maxLevels, 1) << "F12 does not render what the viewport shows; see " << shot << " and "
                              << f12;
    // The saved scene holds the camera: the command line renders the same picture through it.
    const std::string cli = (dir / "cli.png").string();
    ASSERT_EQ(runRender(dir, saved + " --camera Shot --output " + cli + " --size " +
                                 std::to_string(viewport.width) + "x" + std::to_string(viewport.height)),
              0)
        << slurp(dir / "render.log");
    EXPECT_LE(compareRgb(viewport, easel::readImage(cli)).maxLevels, 1);
    // And it is not the default framing: the orbit moved the view.
    EXPECT_GT(compareRgb(viewport, size).meanLevels, 2.0);
}
