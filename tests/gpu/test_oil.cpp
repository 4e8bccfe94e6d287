// Oil paint style: CPU references (RGB to Lab, structure tensor and its smoothing, tangent flow, flow-aligned
// smoothing) from the same frame's read-back inputs; strokes that follow the image structure and grow with
// their parameters and controls; impasto only over paint; temporal coherence of the brush noise under
// motion; density twins in watercolor and oil; shipped oil presets; extremes with no NaN/Inf.
#include "io/preset/preset_file.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/style.h"
#include "style_fixture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>

using namespace easel;
using namespace easel::testing;

namespace {

const char* const kOilPasses[] = {"gapsOverlaps",       "bilateralH",      "bilateralV",
                                  "structureTensor",    "tensorSmoothH",   "tensorSmoothV",
                                  "adaptiveSmoothH",    "adaptiveSmoothV", "noiseAdvection",
                                  "pigmentApplication", "flowSmoothing",   "substrateDistortion"};

// Reads image rows bottom-up as GL does (the Images are top-down): texel (x, y) of a GL texture of height h
// is img.at(x, h - 1 - y). CPU references work in GL coordinates so that they match the shaders' offsets.
struct GlView {
    const Image& img;
    float at(int x, int y, int c) const {
        x = std::clamp(x, 0, img.width - 1);
        y = std::clamp(y, 0, img.height - 1);
        return img.at(x, img.height - 1 - y, c);
    }
    // Bilinear fetch at a position in pixels (texel centres at +0.5), clamp-to-edge.
    float bilinear(float px, float py, int c) const {
        float fx = px - 0.5f, fy = py - 0.5f;
        int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
        float ax = fx - static_cast<float>(x0), ay = fy - static_cast<float>(y0);
        float a = at(x0, y0, c), b = at(x0 + 1, y0, c), d = at(x0, y0 + 1, c), e = at(x0 + 1, y0 + 1, c);
        return (a * (1 - ax) + b * ax) * (1 - ay) + (d * (1 - ax) + e * ax) * ay;
    }
};

glm::vec3 cpuLab(glm::vec3 s) {
    auto lin = [](float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); };
    glm::vec3 l(lin(s.r), lin(s.g), lin(s.b));
    float X = (0.4124564f * l.r + 0.3575761f * l.g + 0.1804375f * l.b) / 0.95047f;
    float Y = 0.2126729f * l.r + 0.7151522f * l.g + 0.0721750f * l.b;
    float Z = (0.0193339f * l.r + 0.1191920f * l.g + 0.9503041f * l.b) / 1.08883f;
    auto f = [](float t) { return t > 0.008856452f ? std::cbrt(t) : t / 0.128418549f + 0.137931034f; };
    float L = 116.0f * f(Y) - 16.0f, a = 500.0f * (f(X) - f(Y)), b = 200.0f * (f(Y) - f(Z));
    return {L / 100.0f, 0.5f + a / 254.0f, 0.5f + b / 254.0f};
}

// Tangent (minor eigenvector) and anisotropy of a structure tensor (E, F, G), as documented in the shader.
glm::vec3 cpuFlow(double E, double F, double G) {
    double root = std::sqrt(std::max((E - G) * (E - G) + 4.0 * F * F, 0.0));
    double l1 = 0.5 * (E + G + root), l2 = 0.5 * (E + G - root);
    glm::dvec2 a(l1 - E, -F), b(-F, l1 - G);
    glm::dvec2 v = glm::dot(a, a) >= glm::dot(b, b) ? a : b;
    double len = glm::length(v);
    glm::dvec2 t = len > 1e-12 ? v / len : glm::dvec2(0.0, 1.0);
    double sum = l1 + l2;
    return {static_cast<float>(t.x), static_cast<float>(t.y),
            static_cast<float>(sum > 1e-12 ? std::clamp((l1 - l2) / sum, 0.0, 1.0) : 0.0)};
}

// Normalised autocorrelation of channel c along (dx, dy) at lag k over pixels where mask(x, y).
double autocorrelation(const Image& img, int c, int dx, int dy, int k,
                       const std::function<bool(int, int)>& mask) {
    double s = 0, s2 = 0, sxy = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            int x2 = x + dx * k, y2 = y + dy * k;
            if (x2 < 0 || y2 < 0 || x2 >= img.width || y2 >= img.height) continue;
            if (!mask(x, y) || !mask(x2, y2)) continue;
            double a = img.at(x, y, c), b = img.at(x2, y2, c);
            s += a;
            s2 += a * a;
            sxy += a * b;
            ++n;
        }
    if (n < 10) return 0.0;
    double m = s / n, var = s2 / n - m * m;
    return var > 1e-12 ? (sxy / n - m * m) / var : 0.0;
}

// The lag (interpolated, in pixels) at which the autocorrelation first falls below 0.5.
double correlationLength(const Image& img, int c, int dx, int dy, const std::function<bool(int, int)>& mask) {
    double prev = 1.0;
    for (int k = 1; k < 64; ++k) {
        double r = autocorrelation(img, c, dx, dy, k, mask);
        if (r < 0.5) return (k - 1) + (prev - 0.5) / std::max(prev - r, 1e-9);
        prev = r;
    }
    return 64.0;
}

// The impasto relief's slope length at (x, y), as the impasto lighting computes it at render scale 1:
// bump = impasto / 10 x min(mask, 2), slope = bump x central differences of the paint's height (paint.A).
double reliefAt(const Image& paintImg, const Image& mask, int x, int y, double impasto) {
    auto hAt = [&](int xx, int yy) {
        xx = std::clamp(xx, 0, paintImg.width - 1);
        yy = std::clamp(yy, 0, paintImg.height - 1);
        return static_cast<double>(std::clamp(paintImg.at(xx, yy, 3), -4.0f, 5.0f));
    };
    double bump = impasto / 10.0 * std::min(static_cast<double>(mask.at(x, y, 0)), 2.0);
    double gx = 0.5 * (hAt(x + 1, y) - hAt(x - 1, y)), gy = 0.5 * (hAt(x, y + 1) - hAt(x, y - 1));
    return std::min(std::hypot(bump * gx, bump * gy), 64.0 * std::sqrt(2.0));
}

class Oil : public StyleTest {
  protected:
    Oil() : StyleTest("oil", {std::begin(kOilPasses), std::end(kOilPasses)}) {}
};

Scene demoOil() {
    Scene s = makeDemoScene();
    s.stylization.style = "oil";
    return s;
}

} // namespace

TEST_F(Oil, AllPassesRunInOrderImpastoLightingReplacesSubstrateLightingAndEveryTargetIsFinite) {
    Scene scene = demoOil();
    renderer->setTargetSharing(false); // every target is read after the frame
    renderFrame(scene, 96, 64);
    std::vector<std::string> names;
    for (const auto& p : renderer->graph().passes()) names.push_back(p.decl.name);
    std::vector<std::string> expected = {"scene", "adjustLoad", "edgeDetection"};
    expected.insert(expected.end(), std::begin(kOilPasses), std::end(kOilPasses));
    expected.push_back("antiAliasing");
    expected.push_back("impastoLighting");
    EXPECT_EQ(names, expected);
    for (const auto& t : renderer->graph().targets()) {
        EXPECT_TRUE(allFinite(renderer->readTarget(t.name))) << t.name;
        if (t.name == "lab" || t.name == "tensor" || t.name == "tensorTmp" || t.name == "noiseCoords") {
            EXPECT_EQ(t.format, TargetFormat::RGBA32F) << t.name;
        }
    }
    Image oil = renderer->readTarget("output");
    scene.stylization.style = "framework";
    renderFrame(scene, 96, 64);
    Image fw = renderer->readTarget("output");
    double diff = 0.0;
    for (size_t i = 0; i < oil.pixels.size(); ++i) diff += std::abs(oil.pixels[i] - fw.pixels[i]);
    EXPECT_GT(diff / static_cast<double>(oil.pixels.size()), 0.005);
}

TEST_F(Oil, RgbToLabMatchesCpuReference) {
    // The bilateral V pass writes the smoothed colour and its Lab. Without colour smoothing the colour it
    // writes (and the test reads back) is exactly the one converted; with it, the conversion happens before
    // the colour is rounded to the stylization's format.
    Scene scene = demoOil();
    scene.stylization.params["paintSmoothing"] = 0.0;
    enableUpTo("bilateralV");
    renderer->keepTargets({"lab"}); // read after the frame
    renderFrame(scene, 64, 40);
    Image in = renderer->readTarget("stylization"), lab = renderer->readTarget("lab");
    float maxErr = 0.0f;
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            glm::vec3 ref = cpuLab(glm::clamp(glm::vec3(pixel(in, x, y)), 0.0f, 1.0f));
            for (int c = 0; c < 3; ++c) maxErr = std::max(maxErr, std::abs(lab.at(x, y, c) - ref[c]));
        }
    std::printf("RGB to Lab: max error %.2e\n", maxErr);
    EXPECT_LT(maxErr, 2e-4f);
    // Known values: white is L 100, a = b = 0; pure red L 53.24, a 80.09, b 67.20.
    glm::vec3 white = cpuLab(glm::vec3(1.0f)), red = cpuLab(glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_NEAR(white.x, 1.0f, 1e-3f);
    EXPECT_NEAR(white.y, 0.5f, 1e-3f);
    EXPECT_NEAR(red.x * 100.0f, 53.24f, 0.05f);
    EXPECT_NEAR((red.y - 0.5f) * 254.0f, 80.09f, 0.1f);
    EXPECT_NEAR((red.z - 0.5f) * 254.0f, 67.20f, 0.1f);
}

TEST_F(Oil, StructureTensorItsSmoothingAndTheFlowMatchCpuReferences) {
    Scene scene = demoOil();
    scene.stylization.params["paintStrokeWidth"] = 2.0;
    const int w = 64, h = 40;
    enableUpTo("structureTensor");
    renderer->keepTargets({"lab", "tensor", "tensorTmp", "flow"}); // read after the frame
    renderFrame(scene, w, h);
    Image lab = renderer->readTarget("lab"), raw = renderer->readTarget("tensor");
    GlView L{lab}, R{raw};
    double maxErr = 0.0, maxVal = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec3 gx(0.0), gy(0.0);
            for (int c = 0; c < 3; ++c) {
                auto v = [&](int dx, int dy) { return static_cast<double>(L.at(x + dx, y + dy, c)); };
                gx[c] = (v(1, -1) + 2 * v(1, 0) + v(1, 1) - v(-1, -1) - 2 * v(-1, 0) - v(-1, 1)) / 4.0;
                gy[c] = (v(-1, 1) + 2 * v(0, 1) + v(1, 1) - v(-1, -1) - 2 * v(0, -1) - v(1, -1)) / 4.0;
            }
            glm::dvec3 ref(glm::dot(gx, gx), glm::dot(gx, gy), glm::dot(gy, gy));
            for (int c = 0; c < 3; ++c) {
                maxErr = std::max(maxErr, std::abs(R.at(x, y, c) - ref[c]));
                maxVal = std::max(maxVal, std::abs(ref[c]));
            }
        }
    std::printf("structure tensor: max error %.2e (max value %.3f)\n", maxErr, maxVal);
    EXPECT_GT(maxVal, 1e-3);
    EXPECT_LT(maxErr, 1e-5 + 1e-5 * maxVal);

    // Gaussian smoothing (sigma = paintStrokeWidth, separable, 1.5 sigma a side, clamp addressing).
    enableUpTo("tensorSmoothV");
    renderFrame(scene, w, h);
    Image smooth = renderer->readTarget("tensor");
    // The adaptive flow: the edge-stopped smoothing of the smoothed tensor and its tangent flow, written by
    // one pass (adaptiveSmoothV). With fidelity 0 no tap stops, so the reference is the plain separable
    // Gaussian of sigma 2 x width at 3 taps a side out to 2 sigma, at the texels nearest to 2 sigma k / 3
    // (clamp addressing), then the flow.
    scene.stylization.params["paintStrokeFidelity"] = 0.0;
    enableUpTo("adaptiveSmoothV");
    renderFrame(scene, w, h);
    Image flow = renderer->readTarget("flow");
    GlView S{smooth}, Fl{flow};
    const double sigma = 2.0;
    const int radius = 3; // 1.5 sigma
    std::vector<double> tmp(static_cast<size_t>(w * h * 3));
    auto gw = [&](int i) { return std::exp(-0.5 * i * i / (sigma * sigma)); };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                double sum = 0, ws = 0;
                for (int i = -radius; i <= radius; ++i) {
                    sum += gw(i) * R.at(x + i, y, c);
                    ws += gw(i);
                }
                tmp[static_cast<size_t>((y * w + x) * 3 + c)] = sum / ws;
            }
    const double sigmaA = 2.0 * sigma, stepA = 2.0 * sigmaA / 3.0;
    std::vector<double> adaptH(static_cast<size_t>(w * h * 3));
    auto at = [&](const std::vector<double>& v, int x, int y, int c) {
        x = std::clamp(x, 0, w - 1);
        y = std::clamp(y, 0, h - 1);
        return v[static_cast<size_t>((y * w + x) * 3 + c)];
    };
    // The tap offsets: the texel nearest to k x step, at least k px.
    auto tapAt = [&](int i) { return std::max(static_cast<int>(std::floor(i * stepA + 0.5)), i); };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                double sum = S.at(x, y, c), ws = 1.0;
                for (int sgn = -1; sgn <= 1; sgn += 2)
                    for (int i = 1; i <= 3; ++i) {
                        const int o = tapAt(i);
                        double wt = std::exp(-0.5 * o * o / (sigmaA * sigmaA));
                        sum += wt * S.at(std::clamp(x + sgn * o, 0, w - 1), y, c);
                        ws += wt;
                    }
                adaptH[static_cast<size_t>((y * w + x) * 3 + c)] = sum / ws;
            }
    double smoothErr = 0.0, flowErr = 0.0, anisoErr = 0.0;
    int flowCount = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec3 ref(0.0), adapted(0.0);
            for (int c = 0; c < 3; ++c) {
                double sum = 0, ws = 0;
                for (int i = -radius; i <= radius; ++i) {
                    int yy = std::clamp(y + i, 0, h - 1);
                    sum += gw(i) * tmp[static_cast<size_t>((yy * w + x) * 3 + c)];
                    ws += gw(i);
                }
                ref[c] = sum / ws;
                smoothErr = std::max(smoothErr, std::abs(S.at(x, y, c) - ref[c]));
                sum = at(adaptH, x, y, c);
                ws = 1.0;
                for (int sgn = -1; sgn <= 1; sgn += 2)
                    for (int i = 1; i <= 3; ++i) {
                        const int o = tapAt(i);
                        double wt = std::exp(-0.5 * o * o / (sigmaA * sigmaA));
                        sum += wt * at(adaptH, x, y + sgn * o, c);
                        ws += wt;
                    }
                adapted[c] = sum / ws;
            }
            // The flow of the CPU's edge-stopped smoothing of the read-back smoothed tensor.
            glm::vec3 f = cpuFlow(adapted.x, adapted.y, adapted.z);
            anisoErr = std::max(anisoErr, static_cast<double>(std::abs(Fl.at(x, y, 2) - f.z)));
            if (f.z > 0.05f && adapted.x + adapted.z > 1e-6) {
                double d = std::abs(Fl.at(x, y, 0) * f.x + Fl.at(x, y, 1) * f.y); // sign is free
                flowErr = std::max(flowErr, 1.0 - d);
                ++flowCount;
            }
        }
    std::printf("tensor smoothing: max error %.2e; adaptive flow: %d anisotropic pixels, max 1 - |cos| %.2e, "
                "anisotropy max error %.2e\n",
                smoothErr, flowCount, flowErr, anisoErr);
    // Bilinear pairs: the filter weights of a GPU have limited sub-texel precision (1/256 on llvmpipe).
    EXPECT_LT(smoothErr, 0.01 * maxVal + 1e-6);
    EXPECT_GT(flowCount, 100);
    EXPECT_LT(flowErr, 1e-3);
    EXPECT_LT(anisoErr, 1e-3);
}

TEST_F(Oil, FlowAlignedSmoothingMatchesCpuReference) {
    Scene scene = demoOil();
    scene.stylization.params["paintStrokeLength"] = 4.0;
    const int w = 64, h = 40;
    enableUpTo("pigmentApplication");
    renderFrame(scene, w, h);
    Image in = renderer->readTarget("paint"), flow = renderer->readTarget("flow");
    enableUpTo("flowSmoothing");
    renderFrame(scene, w, h);
    Image out = renderer->readTarget("paint");
    GlView I{in}, F{flow}, O{out};
    const float sigma = 4.0f, reach = 6.0f;
    const int steps = 3; // ceil(reach / 2.5)
    const float hstep = reach / steps;
    double maxErr = 0.0, sumErr = 0.0, change = 0.0;
    int n = 0, over = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec4 sum(0.0f);
            for (int c = 0; c < 4; ++c) sum[c] = I.at(x, y, c);
            float ws = 1.0f;
            glm::vec2 t0(F.at(x, y, 0), F.at(x, y, 1));
            for (int s = -1; s <= 1; s += 2) {
                glm::vec2 p(x + 0.5f, y + 0.5f), t = static_cast<float>(s) * t0;
                for (int i = 1; i <= steps; ++i) {
                    p += t * hstep;
                    float wgt = std::exp(-0.5f * (i * hstep) * (i * hstep) / (sigma * sigma));
                    for (int c = 0; c < 4; ++c) sum[c] += wgt * I.bilinear(p.x, p.y, c);
                    ws += wgt;
                    if (i == steps / 2) {
                        int fx = std::clamp(static_cast<int>(std::floor(p.x)), 0, w - 1);
                        int fy = std::clamp(static_cast<int>(std::floor(p.y)), 0, h - 1);
                        glm::vec2 tn(F.at(fx, fy, 0), F.at(fx, fy, 1));
                        t = glm::dot(tn, t) < 0.0f ? -tn : tn;
                    }
                }
            }
            for (int c = 0; c < 4; ++c) {
                double e = std::abs(O.at(x, y, c) - sum[c] / ws);
                maxErr = std::max(maxErr, e);
                over += e > 0.02;
                sumErr += e;
                change += std::abs(O.at(x, y, c) - I.at(x, y, c));
                ++n;
            }
        }
    std::printf(
        "flow-aligned smoothing: mean error %.2e, max error %.2e, %.2f%% of values off by > 0.02 (mean "
        "change %.3f)\n",
        sumErr / n, maxErr, 100.0 * over / n, change / n);
    EXPECT_GT(change / n, 0.005); // it smooths
    EXPECT_LT(sumErr / n, 5e-4);  // half-float storage and bilinear weight precision
    EXPECT_LT(maxErr, 5e-3);
    EXPECT_EQ(over, 0);
}

namespace {

// Horizontal stripes of two colours, `period` px apart at the given image height, facing the camera.
Scene stripeScene(int count) {
    Scene scene;
    for (int i = 0; i < count; ++i) {
        glm::vec3 colour = (i % 2) ? glm::vec3(0.85f, 0.7f, 0.3f) : glm::vec3(0.2f, 0.3f, 0.6f);
        addObject(
            scene, "Stripe" + std::to_string(i), makeBox(glm::vec3(8.0f, 0.5f, 0.2f)), colour,
            glm::vec3(0.0f, 0.5f * static_cast<float>(i) - 0.25f * static_cast<float>(count - 1), 0.0f));
    }
    scene.stylization.style = "oil";
    scene.stylization.params["substrateDistortion"] = 0.0;
    return scene;
}

} // namespace

TEST_F(Oil, StrokesBlurAlongStripesAndKeepThemAcross) {
    // 16 stripes in a 128 x 128 frame: about 7 px each. The tangent flow must run along them (x); the flow
    // smoothing of the brush noise then correlates along x far more than across, and the stripes' colours
    // survive it.
    front = true;
    Scene scene = stripeScene(16);
    renderFrame(scene, 128, 128);
    Image paintImg = renderer->readTarget("paint"), flow = renderer->readTarget("flow");
    Image cov = renderer->readTarget("colour"), before = renderer->readTarget("colour");
    dumpImage(renderer->readTarget("output"), "oil_stripes");
    auto inside = [&](int x, int y) { return x > 8 && x < 120 && cov.at(x, y, 3) > 0.5f; };
    double along = correlationLength(paintImg, 3, 1, 0, inside);
    double across = correlationLength(paintImg, 3, 0, 1, inside);
    double aligned = 0.0;
    int n = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x)
            if (inside(x, y)) {
                aligned += std::abs(flow.at(x, y, 0));
                ++n;
            }
    aligned /= std::max(n, 1);
    // Colour across: the smoothed paint stays within 0.1 of the stripe's own colour on 90% of its pixels.
    int kept = 0, total = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            if (!inside(x, y)) continue;
            glm::vec3 a = glm::vec3(pixel(paintImg, x, y)), b = glm::vec3(pixel(before, x, y));
            kept += glm::length(a - b) < 0.1f;
            ++total;
        }
    std::printf(
        "stripes: |flow.x| %.3f; noise correlation length along %.2f px, across %.2f px; colour kept on "
        "%.1f%%\n",
        aligned, along, across, 100.0 * kept / std::max(total, 1));
    EXPECT_GT(aligned, 0.95);
    EXPECT_GT(along, 2.5 * across);
    EXPECT_GT(static_cast<double>(kept) / total, 0.9);
}

TEST_F(Oil, StrokeLengthAndWidthGrowWithTheirParametersAndWithPaintedAbstraction) {
    // Two columns of wide horizontal stripes (the flow runs along x); the left column's stripes can be
    // painted. Stroke length is the brush noise's correlation length along x, width the one along y.
    front = true;
    Scene scene;
    std::vector<int> leftNodes;
    for (int col = 0; col < 2; ++col)
        for (int i = 0; i < 6; ++i) {
            glm::vec3 colour = (i % 2) ? glm::vec3(0.85f, 0.7f, 0.3f) : glm::vec3(0.2f, 0.3f, 0.6f);
            int node = addObject(scene, "Stripe" + std::to_string(col) + std::to_string(i),
                                 makeBox(glm::vec3(3.9f, 1.0f, 0.2f)), colour,
                                 glm::vec3(col ? 2.0f : -2.0f, static_cast<float>(i) - 2.5f, 0.0f));
            if (col == 0) leftNodes.push_back(node);
        }
    scene.stylization.style = "oil";
    scene.stylization.params["substrateDistortion"] = 0.0;
    const int w = 256, h = 128;
    auto measure = [&](bool leftHalf, int dx, int dy) {
        renderer->invalidateScene();
        renderFrame(scene, w, h);
        Image p = renderer->readTarget("paint"), cov = renderer->readTarget("colour");
        auto mask = [&](int x, int y) {
            int xi = x % (w / 2);
            return cov.at(x, y, 3) > 0.5f && (x < w / 2) == leftHalf && xi > 10 && xi < w / 2 - 10;
        };
        return correlationLength(p, 3, dx, dy, mask);
    };
    auto paintLeft = [&](glm::vec3 v) {
        for (int node : leftNodes) paint(scene, node, ControlMap::Abstraction, v);
    };
    scene.stylization.params["paintStrokeLength"] = 3.0;
    double len3 = measure(false, 1, 0);
    scene.stylization.params["paintStrokeLength"] = 10.0;
    double len10 = measure(false, 1, 0);
    scene.stylization.params["paintStrokeLength"] = 4.0;
    paintLeft(glm::vec3(0.0f, 0.0f, 1.0f));
    double lenPainted = measure(true, 1, 0), lenTwin = measure(false, 1, 0);
    paintLeft(glm::vec3(0.0f));
    scene.stylization.params["paintStrokeWidth"] = 1.5;
    double wid15 = measure(false, 0, 1);
    scene.stylization.params["paintStrokeWidth"] = 5.0;
    double wid5 = measure(false, 0, 1);
    scene.stylization.params["paintStrokeWidth"] = 3.0;
    paintLeft(glm::vec3(1.0f, 0.0f, 0.0f));
    double widPainted = measure(true, 0, 1), widTwin = measure(false, 0, 1);
    std::printf(
        "stroke length (correlation along the flow, px): %.2f at 3, %.2f at 10; length 4: %.2f painted "
        "abstraction.B +1, %.2f twin\n",
        len3, len10, lenPainted, lenTwin);
    std::printf(
        "stroke width (correlation across the flow, px): %.2f at 1.5, %.2f at 5; width 3: %.2f painted "
        "abstraction.R +1, %.2f twin\n",
        wid15, wid5, widPainted, widTwin);
    EXPECT_GT(len10, 1.5 * len3);
    EXPECT_GT(lenPainted, 1.3 * lenTwin);
    EXPECT_GT(wid5, 1.5 * wid15);
    EXPECT_GT(widPainted, 1.3 * widTwin);
}

TEST_F(Oil, ImpastoHighlightsOnlyOverPaintAndNoneAtZero) {
    front = true;
    Scene scene;
    addObject(scene, "Panel", makeBox(glm::vec3(2.0f, 2.0f, 0.1f)), glm::vec3(0.6f, 0.3f, 0.2f),
              glm::vec3(0.0f));
    addObject(scene, "Spacer", makeBox(glm::vec3(0.01f, 0.01f, 0.01f)), glm::vec3(1.0f),
              glm::vec3(-2.5f, 0, 0));
    scene.stylization.style = "oil";
    const int w = 160, h = 96;
    renderFrame(scene, w, h);
    Image lit = renderer->readTarget("output"), mask = renderer->readTarget("paintMask");
    dumpImage(lit, "oil_impasto");
    ASSERT_TRUE(renderer->graph().setEnabled("impastoLighting", false));
    renderFrame(scene, w, h);
    Image unlit = renderer->readTarget("output");
    ASSERT_TRUE(renderer->graph().setEnabled("impastoLighting", true));
    scene.stylization.params["impasto"] = 0.0;
    renderFrame(scene, w, h);
    Image lit0 = renderer->readTarget("output");
    int paintPx = 0, highlights = 0;
    float flatMax = 0.0f, canvasMax = 0.0f;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float gain = lumaOf(glm::vec3(pixel(lit, x, y))) - lumaOf(glm::vec3(pixel(unlit, x, y)));
            bool painted = mask.at(x, y, 0) >= 0.99f;
            if (painted) {
                ++paintPx;
                highlights += gain > 0.15f;
                for (int c = 0; c < 3; ++c)
                    flatMax = std::max(flatMax, std::abs(lit0.at(x, y, c) - unlit.at(x, y, c)));
            } else if (mask.at(x, y, 0) == 0.0f) {
                for (int c = 0; c < 3; ++c)
                    canvasMax = std::max(canvasMax, std::abs(lit.at(x, y, c) - lit0.at(x, y, c)));
            }
        }
    std::printf(
        "impasto 60: %.2f%% of %d paint pixels highlighted (> 0.15 luma); impasto 0: max change over paint "
        "%.4f; canvas: max change %.2e\n",
        100.0 * highlights / std::max(paintPx, 1), paintPx, flatMax, canvasMax);
    EXPECT_GT(paintPx, 2000);
    EXPECT_GT(highlights, paintPx / 100);
    EXPECT_LT(flatMax, 2.0f / 255.0f);
    EXPECT_EQ(canvasMax, 0.0f);
}

TEST_F(Oil, BrushNoiseMovesWithAnObjectTranslatingByThreePixelsAFrame) {
    Scene scene;
    const int node = addObject(scene, "Panel", makeBox(glm::vec3(2.0f, 1.5f, 0.2f)),
                               glm::vec3(0.6f, 0.3f, 0.2f), glm::vec3(0.0f));
    scene.stylization.style = "oil";
    const int w = 128, h = 96;
    ViewCamera cam = frontView(scene, w, h);
    cam.width = w;
    cam.height = h;
    float depth = glm::length(cam.position()) - 0.1f;
    const float step = 3.0f * cam.pixelsToWorld(1.0f, depth);
    renderer->keepTargets({"velocity", "brushNoise"}); // read after each frame
    auto run = [&](bool advect) {
        renderer->invalidateScene();
        ASSERT_TRUE(renderer->graph().built());
        renderer->graph().setEnabled("noiseAdvection", advect);
        std::vector<Image> noise;
        Image vel;
        for (int f = 0; f < 4; ++f) {
            scene.nodes[static_cast<size_t>(node)].transform.translation.x =
                -0.5f + step * static_cast<float>(f);
            renderer->render(scene, cam, {w, h}, 1.0f);
            noise.push_back(renderer->readTarget("brushNoise"));
            vel = renderer->readTarget("velocity");
        }
        Image cov = renderer->readTarget("colour");
        double vx = 0.0, warped = 0.0, still = 0.0;
        int n = 0;
        for (int y = 8; y < h - 8; ++y)
            for (int x = 8; x < w - 8; ++x) {
                if (cov.at(x, y, 3) < 0.5f || cov.at(x - 8, y, 3) < 0.5f || cov.at(x + 8, y, 3) < 0.5f)
                    continue;
                vx += vel.at(x, y, 0);
                warped += std::abs(noise[3].at(x, y, 0) - noise[2].at(x - 3, y, 0));
                still += std::abs(noise[3].at(x, y, 0) - noise[2].at(x, y, 0));
                ++n;
            }
        ASSERT_GT(n, 500);
        vx /= n;
        std::printf("%s: velocity %.3f px/frame; mean frame difference after warping by it %.4f, without "
                    "warping %.4f\n",
                    advect ? "advected" : "screen-space (advection off)", vx, warped / n, still / n);
        EXPECT_NEAR(vx, 3.0, 0.05);
        if (advect) {
            EXPECT_LT(warped / n, 0.1 * still / n);
        } else {
            EXPECT_GT(warped / n, 5.0 * still / n + 1e-4); // the shower door: it stays put on screen
        }
    };
    renderer->render(scene, cam, {w, h}, 1.0f);
    run(true);
    run(false);
}

namespace {

// Three spheres of one colour side by side, seen from the front; `painted` values on the left and right ones.
Scene threeTwins(ControlMap map, glm::vec3 left, glm::vec3 right, std::array<int, 3>& n) {
    Scene scene;
    const float xs[3] = {-2.3f, 0.0f, 2.3f};
    for (int i = 0; i < 3; ++i)
        n[static_cast<size_t>(i)] = addObject(scene, "S" + std::to_string(i), makeSphere(1.0f, 48, 24),
                                              glm::vec3(0.75f, 0.45f, 0.3f), glm::vec3(xs[i], 0.0f, 0.0f));
    paint(scene, n[0], map, left);
    paint(scene, n[2], map, right);
    return scene;
}

// Per third of the image (one twin each), over the object's pixels: mean luma, distance to white paper,
// distance to the canvas (the mean colour of the background in the same render), chroma (max - min of
// RGB), relief (slope length), and the share of pixels within 0.05 of the canvas colour.
struct Thirds {
    double luma[3] = {}, dist[3] = {}, toCanvas[3] = {}, chroma[3] = {}, relief[3] = {}, canvasShare[3] = {};
    double canvasChroma = 0.0;
};

double chromaOf(glm::vec3 c) {
    return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b});
}

// paintImg / mask: the oil's paint and paintMask targets (empty: no relief).
Thirds measureThirds(const Image& out, const Image& cov, const Image& paintImg = {}, const Image& mask = {}) {
    Thirds m;
    glm::dvec3 canvas(0.0);
    int nCanvas = 0;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            if (cov.at(x, y, 3) < 0.01f) {
                canvas += glm::dvec3(glm::vec3(pixel(out, x, y)));
                ++nCanvas;
            }
    canvas /= std::max(nCanvas, 1);
    m.canvasChroma = chromaOf(glm::vec3(canvas));
    int cnt[3] = {0, 0, 0};
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            if (cov.at(x, y, 3) < 0.5f) continue;
            int t = std::clamp(x * 3 / out.width, 0, 2);
            glm::vec3 c = glm::vec3(pixel(out, x, y));
            double d = glm::length(glm::dvec3(c) - canvas);
            m.luma[t] += lumaOf(c);
            m.dist[t] += glm::length(glm::vec3(1.0f) - c);
            m.toCanvas[t] += d;
            m.chroma[t] += chromaOf(c);
            m.canvasShare[t] += d < 0.05;
            if (!paintImg.pixels.empty()) m.relief[t] += reliefAt(paintImg, mask, x, y, 60.0);
            ++cnt[t];
        }
    for (int t = 0; t < 3; ++t)
        for (double* v : {m.luma, m.dist, m.toCanvas, m.chroma, m.relief, m.canvasShare})
            v[t] /= std::max(cnt[t], 1);
    return m;
}

} // namespace

TEST_F(Oil, DensityPlusOneIsDenserAndMinusOneThinnerInWatercolorAndOil) {
    front = true;
    std::array<int, 3> n{};
    Scene scene =
        threeTwins(ControlMap::Pigment, glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 0.0f, -1.0f), n);
    const int w = 192, h = 64;
    for (const char* style : {"watercolor", "oil"}) {
        const bool oil = std::string(style) == "oil";
        scene.stylization.style = style;
        renderer->invalidateScene();
        renderFrame(scene, w, h);
        Image out = renderer->readTarget("output"), cov = renderer->readTarget("colour");
        Thirds m =
            oil ? measureThirds(out, cov, renderer->readTarget("paint"), renderer->readTarget("paintMask"))
                : measureThirds(out, cov);
        dumpImage(out, std::string("density_twins_") + style);
        std::printf(
            "%s: luma %.3f / %.3f / %.3f (+1 / 0 / -1), distance to paper %.3f / %.3f / %.3f, to the "
            "canvas %.3f / %.3f / %.3f, chroma %.3f / %.3f / %.3f (canvas %.3f), relief %.3f / %.3f / "
            "%.3f\n",
            style, m.luma[0], m.luma[1], m.luma[2], m.dist[0], m.dist[1], m.dist[2], m.toCanvas[0],
            m.toCanvas[1], m.toCanvas[2], m.chroma[0], m.chroma[1], m.chroma[2], m.canvasChroma, m.relief[0],
            m.relief[1], m.relief[2]);
        EXPECT_LT(m.luma[0], m.luma[1] - 0.03) << style;
        EXPECT_GT(m.luma[2], m.luma[1] + 0.03) << style;
        if (!oil) {
            EXPECT_LT(m.dist[2], 0.5 * m.dist[1]) << style;
            continue;
        }
        EXPECT_GT(m.relief[0], 1.3 * m.relief[1]); // thicker paint, more relief
        // Thin paint at -1 is a scumble: lighter and flatter than at 0, the canvas showing through, but the
        // object's colour still there (well away from the canvas, a clear share of its chroma).
        EXPECT_LT(m.dist[2], 0.8 * m.dist[1]);
        EXPECT_LT(m.relief[2], 0.6 * m.relief[1]);
        EXPECT_GT(m.toCanvas[2], 0.08);
        EXPECT_GT(m.toCanvas[2], 0.25 * m.toCanvas[1]);
        EXPECT_GT(m.chroma[2], m.canvasChroma + 0.05);
        EXPECT_GT(m.chroma[2], 0.25 * m.chroma[1]);
        EXPECT_LT(m.canvasShare[2], 0.5); // not bare canvas
    }
}

TEST_F(Oil, DryBrushAtMinusOneLeavesABrokenLayerInTheObjectsColour) {
    // Application -1 (pigment.G): paint only on the high weave, canvas in its valleys; +1 (a heavier load)
    // does not lighten anything.
    front = true;
    std::array<int, 3> n{};
    Scene scene =
        threeTwins(ControlMap::Pigment, glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, -1.0f, 0.0f), n);
    scene.stylization.style = "oil";
    renderFrame(scene, 192, 64);
    Image out = renderer->readTarget("output"), cov = renderer->readTarget("colour");
    Thirds m = measureThirds(out, cov);
    dumpImage(out, "oil_dry_brush_twins");
    std::printf("dry brush: luma %.3f / %.3f / %.3f (+1 / 0 / -1), to the canvas %.3f / %.3f / %.3f, chroma "
                "%.3f / %.3f / %.3f (canvas %.3f), pixels at the canvas colour %.1f%% / %.1f%% / %.1f%%\n",
                m.luma[0], m.luma[1], m.luma[2], m.toCanvas[0], m.toCanvas[1], m.toCanvas[2], m.chroma[0],
                m.chroma[1], m.chroma[2], m.canvasChroma, 100 * m.canvasShare[0], 100 * m.canvasShare[1],
                100 * m.canvasShare[2]);
    EXPECT_LE(m.luma[0], m.luma[1] + 0.01);
    EXPECT_GT(m.luma[2], m.luma[1] + 0.03);               // lighter: canvas shows
    EXPECT_GT(m.canvasShare[2], m.canvasShare[1] + 0.05); // bare canvas in the weave's valleys ...
    EXPECT_LT(m.canvasShare[2], 0.8);                     // ... but paint on its peaks
    EXPECT_GT(m.toCanvas[2], 0.25 * m.toCanvas[1]);
    EXPECT_GT(m.chroma[2], m.canvasChroma + 0.05);
    EXPECT_GT(m.chroma[2], 0.25 * m.chroma[1]);
}

TEST_F(Oil, EveryDeclaredChannelChangesTheRenderAndTheUnusedOnesAreListed) {
    Scene scene;
    const int left = twinSpheres(scene);
    sweepChannels(scene, left);
}

TEST_F(Oil, ShippedOilPresetsLoadRenderAndDiffer) {
    std::vector<std::pair<std::string, Image>> outs;
    for (const auto& entry : std::filesystem::directory_iterator(shippedPresetFolder(PresetType::Style))) {
        if (entry.path().extension() != ".json") continue;
        Scene scene = makeDemoScene();
        PresetApplyResult r = applyStylePresetFile(entry.path().string(), scene.stylization);
        ASSERT_TRUE(r.ok) << r.error;
        if (scene.stylization.style != "oil") continue;
        EXPECT_TRUE(r.warnings.empty()) << entry.path() << ": " << r.warnings.front();
        renderer->invalidateScene();
        renderFrame(scene, 96, 54);
        Image out = renderer->readTarget("output");
        EXPECT_TRUE(allFinite(out)) << entry.path();
        EXPECT_TRUE(std::filesystem::exists(presetThumbnailPath(entry.path().string()))) << entry.path();
        outs.emplace_back(entry.path().stem().string(), out);
    }
    ASSERT_GE(outs.size(), 4u);
    for (size_t a = 0; a < outs.size(); ++a)
        for (size_t b = a + 1; b < outs.size(); ++b) {
            double diff = 0.0;
            for (size_t i = 0; i < outs[a].second.pixels.size(); ++i)
                diff += std::abs(outs[a].second.pixels[i] - outs[b].second.pixels[i]);
            EXPECT_GT(diff / static_cast<double>(outs[a].second.pixels.size()), 0.005)
                << outs[a].first << " vs " << outs[b].first;
        }
}

TEST(StyleDecls, NoParameterSharesItsUniformNameWithATarget) {
    // Parameters reach shaders as `u_<name>` and targets as `sampler2D u_<name>`: one name for both would
    // bind a float to a sampler (the oil style has a parameter "impasto" and so no target of that name).
    for (const StyleDecl& s : styleDecls()) {
        std::vector<TargetDecl> targets = frameworkDecl().targets;
        targets.insert(targets.end(), s.targets.begin(), s.targets.end());
        for (const TargetDecl& t : targets)
            EXPECT_EQ(findParam(s, t.name), nullptr) << s.name << ": target and parameter '" << t.name << "'";
    }
}
