// Paper in motion (the framework's substrateMotion): screen-fixed paper stays put on screen while the camera
// moves (the shower-door effect); camera-following paper moves with a pan, scales with a dolly and keeps its
// grain size over a 4x zoom. Measured on the substrate target of an empty scene (the paper alone).
#include "gpu_fixture.h"
#include "material_helpers.h"
#include "render_helpers.h"
#include "style/substrate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace easel;
using namespace easel::testing;

namespace {

constexpr int kW = 512, kH = 384;

// Looks along -z from `eye` (no rotation): a pan (truck) moves the eye sideways, a dolly along z.
ViewCamera straightOn(glm::vec3 eye) {
    return lookAtCamera(kW, kH, eye, eye + glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
}

// The paper's height (substrate B) as a kW x kH grid, row 0 at the top.
struct Heights {
    int w = 0, h = 0;
    std::vector<float> v;
    float at(int x, int y) const { return v[static_cast<size_t>(y) * static_cast<size_t>(w) + x]; }
    // Bilinear, clamped at the borders.
    float sample(float x, float y) const {
        x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
        y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
        int x0 = std::min(static_cast<int>(x), w - 2), y0 = std::min(static_cast<int>(y), h - 2);
        float fx = x - x0, fy = y - y0;
        return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) +
               (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
    }
};

double stddev(const Heights& p) {
    double s = 0, s2 = 0;
    for (float x : p.v) s += x, s2 += static_cast<double>(x) * x;
    const double n = static_cast<double>(p.v.size());
    return std::sqrt(std::max(s2 / n - (s / n) * (s / n), 0.0));
}

// The grain size: the lag (pixels, interpolated) where the paper height's normalised autocorrelation
// falls to 0.5, the mean of the x and y directions.
double grainWidth(const Heights& p) {
    double mean = 0;
    for (float x : p.v) mean += x;
    mean /= static_cast<double>(p.v.size());
    auto corr = [&](int dx, int dy) {
        double s = 0;
        size_t n = 0;
        for (int y = 0; y + dy < p.h; ++y)
            for (int x = 0; x + dx < p.w; ++x) s += (p.at(x, y) - mean) * (p.at(x + dx, y + dy) - mean), ++n;
        return s / static_cast<double>(n);
    };
    const double c0 = corr(0, 0);
    auto halfWidth = [&](int ux, int uy) {
        double prev = 1.0;
        for (int lag = 1; lag < 40; ++lag) {
            const double c = corr(lag * ux, lag * uy) / c0;
            if (c < 0.5) return lag - 1 + (prev - 0.5) / (prev - c);
            prev = c;
        }
        return 40.0;
    };
    return 0.5 * (halfWidth(1, 0) + halfWidth(0, 1));
}

class PaperMotion : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        scene.stylization.style = "framework"; // no meshes: the paper alone
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
        renderer = std::make_unique<render::Renderer>(*shaders);
    }
    Heights paper(const std::string& motion, const ViewCamera& cam, const std::string& dump = "") {
        scene.stylization.params["substrateMotion"] = motion;
        renderer->render(scene, cam, {kW, kH});
        EXPECT_TRUE(shaders->diagnostics().empty()) << shaders->diagnostics().front().log;
        Image img = renderer->readTarget("substrate");
        if (!dump.empty()) dumpImage(img, dump);
        Heights p{img.width, img.height, {}};
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) p.v.push_back(img.at(x, y, 2));
        return p;
    }
    Scene scene;
    std::unique_ptr<gpu::ShaderLibrary> shaders;
    std::unique_ptr<render::Renderer> renderer;
};

// Mean |a(x, y) - b(x - dx, y - dy)| over the pixels where both are inside, in units of the paper's
// standard deviation (0: a is b moved by (dx, dy); about 1.1 for unrelated paper).
double shiftedError(const Heights& a, const Heights& b, float dx, float dy) {
    double s = 0;
    size_t n = 0;
    for (int y = 0; y < a.h; ++y)
        for (int x = 0; x < a.w; ++x) {
            const float sx = x - dx, sy = y - dy;
            if (sx < 0 || sy < 0 || sx > a.w - 1 || sy > a.h - 1) continue;
            s += std::abs(a.at(x, y) - b.sample(sx, sy));
            ++n;
        }
    return s / static_cast<double>(std::max<size_t>(n, 1)) / std::max(stddev(a), 1e-9);
}

} // namespace

TEST(PaperPlacement, AnchorAndScaleFollowTheCamera) {
    const glm::vec2 size(kW, kH);
    const PaperPlacement a = cameraPaperPlacement(straightOn({0, 0, 5}), size);
    ASSERT_TRUE(a.valid);
    EXPECT_NEAR(a.anchorPx.x, kW / 2.0f, 1e-3f);
    EXPECT_NEAR(a.anchorPx.y, kH / 2.0f, 1e-3f);
    EXPECT_NEAR(a.pixelsPerUnit, 0.5f * kH / std::tan(0.45f) / 5.0f, 1e-3f);
    // A truck of 1 unit to the right moves the anchor ppu pixels to the left; a dolly to half the distance
    // doubles the scale; an anchor behind the camera is invalid.
    const PaperPlacement b = cameraPaperPlacement(straightOn({1, 0, 5}), size);
    EXPECT_NEAR(a.anchorPx.x - b.anchorPx.x, a.pixelsPerUnit, 1e-3f);
    EXPECT_NEAR(cameraPaperPlacement(straightOn({0, 0, 2.5f}), size).pixelsPerUnit, 2.0f * a.pixelsPerUnit,
                1e-3f);
    EXPECT_FALSE(cameraPaperPlacement(straightOn({0, 0, -5}), size).valid);
}

// A pan of 24 pixels: camera paper moves 24 pixels with the scene; screen paper stays where it was.
TEST_F(PaperMotion, CameraPaperFollowsAPanScreenPaperStays) {
    const float ppu = cameraPaperPlacement(straightOn({0, 0, 5}), glm::vec2(kW, kH)).pixelsPerUnit;
    const float pan = 24.0f;
    const ViewCamera c1 = straightOn({0, 0, 5}), c2 = straightOn({pan / ppu, 0, 5});
    const Heights cam1 = paper("camera", c1, "paper_camera_pan1"),
                  cam2 = paper("camera", c2, "paper_camera_pan2");
    const Heights scr1 = paper("screen", c1, "paper_screen_pan1"), scr2 = paper("screen", c2);
    // The scene (and the background at the anchor's depth) moves -pan pixels in x: the camera went right.
    const double camErr = shiftedError(cam2, cam1, -pan, 0), scrErr = shiftedError(scr2, scr1, -pan, 0);
    const double scrStill = shiftedError(scr2, scr1, 0, 0), camStill = shiftedError(cam2, cam1, 0, 0);
    std::printf("pan %.0f px: error against the scene's motion: camera %.4f, screen %.4f (paper std); "
                "against no motion: camera %.4f, screen %.4f\n",
                pan, camErr, scrErr, camStill, scrStill);
    RecordProperty("cameraPanError", std::to_string(camErr));
    RecordProperty("screenPanError", std::to_string(scrErr));
    EXPECT_LT(camErr, 0.05); // 8-bit rounding of the target only
    EXPECT_GT(scrErr, 0.5);  // the shower door: the picture moves, its paper does not
    EXPECT_LT(scrStill, 1e-6);
    EXPECT_GT(camStill, 0.5);
}

// A small dolly (5 % closer) scales camera paper about the anchor (the screen centre here).
TEST_F(PaperMotion, CameraPaperScalesWithADolly) {
    const Heights far = paper("camera", straightOn({0, 0, 5})),
                  near = paper("camera", straightOn({0, 0, 5 / 1.05f}));
    // near(x) = far(c + (x - c) / 1.05), c the anchor (pixel centres: c - 0.5 in array coordinates).
    const float cx = kW / 2.0f - 0.5f, cy = kH / 2.0f - 0.5f;
    double scaled = 0, unscaled = 0;
    size_t n = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            scaled += std::abs(near.at(x, y) - far.sample(cx + (x - cx) / 1.05f, cy + (y - cy) / 1.05f));
            unscaled += std::abs(near.at(x, y) - far.at(x, y));
            ++n;
        }
    const double sd = stddev(far);
    scaled /= static_cast<double>(n) * sd;
    unscaled /= static_cast<double>(n) * sd;
    std::printf("dolly 1.05x: error against the scaled frame %.4f, against the unscaled frame %.4f\n", scaled,
                unscaled);
    EXPECT_LT(scaled, 0.25); // the octave weights move by log2(1.05) = 0.07 between the frames
    EXPECT_LT(scaled * 3.0, unscaled);
}

// A 4x dolly in nine steps: camera paper's grain keeps its size within 1.5x; screen paper's is constant.
TEST_F(PaperMotion, CameraPaperKeepsItsGrainOverA4xZoom) {
    double lo = 1e9, hi = 0, screenLo = 1e9, screenHi = 0;
    for (int i = 0; i <= 8; ++i) {
        const float zoom = std::pow(4.0f, static_cast<float>(i) / 8.0f);
        const ViewCamera cam = straightOn({0, 0, 5.0f / zoom});
        const double g =
            grainWidth(paper("camera", cam, i == 0 || i == 8 ? "paper_zoom" + std::to_string(i) : ""));
        const double s = grainWidth(paper("screen", cam));
        std::printf("zoom %.3f: grain width camera %.3f px, screen %.3f px\n", zoom, g, s);
        lo = std::min(lo, g), hi = std::max(hi, g);
        screenLo = std::min(screenLo, s), screenHi = std::max(screenHi, s);
    }
    RecordProperty("cameraGrainRatio", std::to_string(hi / lo));
    std::printf("over 4x: camera grain %.3f..%.3f px (ratio %.3f), screen %.3f..%.3f px\n", lo, hi, hi / lo,
                screenLo, screenHi);
    EXPECT_LT(hi / lo, 1.5);
    EXPECT_LT(screenHi / screenLo, 1.01);
}
