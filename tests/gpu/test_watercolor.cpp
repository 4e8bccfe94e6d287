// Watercolor style passes: semantic tests (what each control and parameter does to the image), CPU
// references for pigment density and edge darkening from the same frame's read-back inputs, render-scale
// invariance, and extremes (controls of +-10, parameters at and beyond their limits) with no NaN/Inf.
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/style.h"
#include "style/substrate.h"
#include "style_fixture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

using namespace easel;
using namespace easel::testing;

namespace {

const char* const kWatercolorPasses[] = {"pigmentDensity",     "separableH",         "separableV",
                                         "bleeding",           "edgeDarkening",      "gapsOverlaps",
                                         "pigmentApplication", "substrateDistortion"};

double psnr(const Image& a, const Image& b) {
    double se = 0.0;
    size_t n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) {
                double d = a.at(x, y, c) - b.at(x, y, c);
                se += d * d;
                ++n;
            }
    double mse = se / static_cast<double>(n);
    return mse <= 0.0 ? 99.0 : 10.0 * std::log10(1.0 / mse);
}

class Watercolor : public StyleTest {
  protected:
    Watercolor() : StyleTest("watercolor", {std::begin(kWatercolorPasses), std::end(kWatercolorPasses)}) {}
};

// Mean of f over the covered pixels (colour alpha > 0.5) of the third `third` (0 = left) of the image.
double meanOverThird(const Image& coverage, int third, const std::function<double(int, int)>& f,
                     int* count = nullptr) {
    double sum = 0.0;
    int n = 0;
    int x0 = coverage.width * third / 3, x1 = coverage.width * (third + 1) / 3;
    for (int y = 0; y < coverage.height; ++y)
        for (int x = x0; x < x1; ++x)
            if (coverage.at(x, y, 3) > 0.5f) {
                sum += f(x, y);
                ++n;
            }
    if (count) *count = n;
    return n ? sum / n : 0.0;
}

} // namespace

TEST_F(Watercolor, AllEightPassesRunInOrderAndEveryTargetIsFinite) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "watercolor";
    renderer->setTargetSharing(false); // every target is read after the frame
    renderFrame(scene, 96, 64);
    expectStylePassesInOrder("antiAliasing");
    for (const auto& t : renderer->graph().targets())
        EXPECT_TRUE(allFinite(renderer->readTarget(t.name))) << t.name;
    // The style changes the image against the framework alone.
    Image wc = renderer->readTarget("stylization");
    scene.stylization.style = "framework";
    renderFrame(scene, 96, 64);
    EXPECT_LT(psnr(wc, renderer->readTarget("stylization")), 40.0);
}

TEST_F(Watercolor, PigmentDensityDarkensPositiveAndDilutesNegativeTowardPaper) {
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.3f, 0.5f, 0.7f));
    const glm::vec3 paper(0.96f, 0.93f, 0.85f);
    scene.stylization.params["substrateColor"] = paper;
    paint(scene, n[0], ControlMap::Pigment, glm::vec3(0.0f, 0.0f, 1.0f));
    paint(scene, n[2], ControlMap::Pigment, glm::vec3(0.0f, 0.0f, -1.0f));
    renderFrame(scene, 150, 50);
    Image cov = renderer->readTarget("colour"), styl = renderer->readTarget("stylization");
    dumpImage(styl, "density");
    auto lum = [&](int x, int y) { return static_cast<double>(lumaOf(glm::vec3(pixel(styl, x, y)))); };
    auto paperDist = [&](int x, int y) {
        return static_cast<double>(glm::length(glm::vec3(pixel(styl, x, y)) - paper));
    };
    int count[3];
    double l[3], d[3];
    for (int i = 0; i < 3; ++i) {
        l[i] = meanOverThird(cov, i, lum, &count[i]);
        d[i] = meanOverThird(cov, i, paperDist);
        ASSERT_GT(count[i], 100) << i;
    }
    std::printf("density +1/0/-1: luma %.3f %.3f %.3f, distance to paper %.3f %.3f %.3f\n", l[0], l[1], l[2],
                d[0], d[1], d[2]);
    EXPECT_LT(l[0], l[1] - 0.05);
    EXPECT_GT(l[2], l[1] + 0.1);
    EXPECT_LT(d[2], 0.25 * d[1]); // -1: diluted to (almost) the bare paper
}

TEST_F(Watercolor, PigmentDensityMatchesCpuReference) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "watercolor";
    const glm::vec3 paper(0.9f, 0.88f, 0.8f);
    scene.stylization.params["substrateColor"] = paper;
    // A spread of densities: -1.5 .. +2 across the vertices of every object.
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        if (scene.nodes[i].mesh < 0) continue;
        for (Primitive& prim : scene.meshes[static_cast<size_t>(scene.nodes[i].mesh)].primitives) {
            auto& v = prim.painted.ensure(ControlMap::Pigment, prim.vertexCount());
            for (size_t k = 0; k < v.size(); ++k)
                v[k] = glm::vec3(0.0f, 0.0f, -1.5f + 3.5f * static_cast<float>((k * 7919) % 101) / 100.0f);
        }
    }
    enableUpTo("");
    for (const char* p : kWatercolorPasses) renderer->graph().setEnabled(p, false);
    renderFrame(scene, 80, 48);
    Image input = renderer->readTarget("stylization");
    renderer->graph().setEnabled("pigmentDensity", true);
    renderFrame(scene, 80, 48);
    Image out = renderer->readTarget("stylization"), ctrl = renderer->readTarget("pigmentCtrl");
    double maxErr = 0.0;
    int varied = 0;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            float rho = std::clamp(ctrl.at(x, y, 2), -10.0f, 10.0f) + 1.0f;
            varied += std::abs(rho - 1.0f) > 0.2f;
            for (int c = 0; c < 3; ++c) {
                float v = std::clamp(input.at(x, y, c), 0.0f, 1.0f);
                float dense = std::pow(std::max(v, 1e-6f), std::max(rho, 0.0f));
                float expect = paper[c] + (dense - paper[c]) * std::clamp(rho, 0.0f, 1.0f);
                maxErr = std::max(maxErr, static_cast<double>(std::abs(expect - out.at(x, y, c))));
            }
            EXPECT_EQ(out.at(x, y, 3), input.at(x, y, 3));
        }
    EXPECT_GT(varied, out.width * out.height / 20);
    EXPECT_LT(maxErr, 2e-3); // RGBA16F round trip
}

// CPU version of the separable passes (H then V) on read-back inputs; `dir` 0 = horizontal.
struct SeparableRef {
    int w, h;
    float radius, tau, width, kgo;
    void run(int dir, const std::vector<glm::vec4>& colourMask, const std::vector<glm::vec4>& edgeIn,
             const Image& depth, const Image& edgeCtrl, std::vector<glm::vec4>& bleedOut,
             std::vector<glm::vec4>& edgeOut) const {
        bleedOut.assign(static_cast<size_t>(w * h), glm::vec4(0.0f));
        edgeOut.assign(static_cast<size_t>(w * h), glm::vec4(0.0f));
        auto d = [&](int x, int y) { return depth.at(std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1), 0); };
        const int taps = static_cast<int>(std::floor(radius + 0.5f));
        const float reach = std::max(radius, 0.5f), sigma = 2.0f * reach;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                auto at = [&](const std::vector<glm::vec4>& img, int a) {
                    int qx = dir == 0 ? x + a : x, qy = dir == 0 ? y : y + a;
                    qx = std::clamp(qx, 0, w - 1);
                    qy = std::clamp(qy, 0, h - 1);
                    return img[static_cast<size_t>(qy * w + qx)];
                };
                auto depthAt = [&](int a) { return dir == 0 ? d(x + a, y) : d(x, y + a); };
                glm::vec4 dst = at(colourMask, 0);
                dst.a = std::clamp(dst.a, 0.0f, 1.0f);
                glm::vec4 sum(0.0f);
                float wsum = 0.0f;
                for (int a = -taps; a <= taps; ++a) {
                    float wt = std::exp(-static_cast<float>(a * a) / (2.0f * sigma * sigma));
                    glm::vec4 src = at(colourMask, a);
                    src.a = std::clamp(src.a, 0.0f, 1.0f);
                    bool bleed = false;
                    if (std::max(src.a, dst.a) >= std::abs(static_cast<float>(a)) / reach) {
                        // The reference's roles: the centre (dst here) is MNPR's source, the tap its
                        // destination; the centre takes the tap when the tap bleeds and the centre is
                        // behind it, or the centre bleeds and is not behind.
                        bool centreBehind = depthAt(0) - tau > depthAt(a);
                        bleed = (src.a > 0.0f && centreBehind) || (dst.a > 0.0f && !centreBehind);
                    }
                    sum += wt * (bleed ? src : dst);
                    wsum += wt;
                }
                glm::vec4 bl = sum / wsum;
                // Width Gaussian (per-pixel radius) and tent.
                float ctrl = std::clamp(edgeCtrl.at(x, y, 1), -10.0f, 10.0f);
                float r = std::clamp(width * (1.0f + 3.0f * ctrl), 1.0f, 80.0f), sg = 0.5f * r;
                float gs = 0.0f, gw = 0.0f, ts = 0.0f, tw = 0.0f;
                for (int a = -static_cast<int>(std::ceil(r)); a <= static_cast<int>(std::ceil(r)); ++a) {
                    float wt = std::exp(-static_cast<float>(a * a) / (2.0f * sg * sg));
                    gs += wt * at(edgeIn, a).y;
                    gw += wt;
                }
                for (int a = -static_cast<int>(std::ceil(kgo)); a <= static_cast<int>(std::ceil(kgo)); ++a) {
                    float wt = 1.0f - std::abs(static_cast<float>(a)) / kgo;
                    if (wt <= 0.0f) continue;
                    ts += wt * at(edgeIn, a).z;
                    tw += wt;
                }
                float go = ts / tw;
                if (dir == 1) {
                    go = go > 1e-4f ? std::pow(go, 1.0f / go) : 0.0f;
                    go = std::pow(go, 2.0f / kgo);
                }
                size_t i = static_cast<size_t>(y * w + x);
                bleedOut[i] = bl;
                edgeOut[i] = glm::vec4(at(edgeIn, 0).x, gs / gw, go, bl.a);
            }
    }
};

std::vector<glm::vec4> planes(const Image& img) {
    std::vector<glm::vec4> v(static_cast<size_t>(img.width * img.height));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) v[static_cast<size_t>(y * img.width + x)] = pixel(img, x, y);
    return v;
}

TEST_F(Watercolor, SeparablePassesMatchCpuReference) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "watercolor";
    scene.stylization.params["bleedingRadius"] = 5.0;
    scene.stylization.params["edgeDarkeningWidth"] = 2.0;
    scene.stylization.params["gapsOverlapsWidth"] = 2.5;
    // Bleeding on the sphere and the box, edge width varied everywhere.
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        if (scene.nodes[i].mesh < 0) continue;
        bool bleeds = scene.nodes[i].name == "Sphere" || scene.nodes[i].name == "Box";
        for (Primitive& prim : scene.meshes[static_cast<size_t>(scene.nodes[i].mesh)].primitives) {
            auto& a = prim.painted.ensure(ControlMap::Abstraction, prim.vertexCount());
            auto& e = prim.painted.ensure(ControlMap::Edge, prim.vertexCount());
            for (size_t k = 0; k < a.size(); ++k) {
                a[k] = glm::vec3(0.0f, 0.0f, bleeds ? 0.3f + 0.7f * static_cast<float>(k % 5) / 4.0f : 0.0f);
                e[k] = glm::vec3(0.0f, -0.3f + 0.6f * static_cast<float>(k % 7) / 6.0f, 0.0f);
            }
        }
    }
    const int W = 64, H = 40;
    enableUpTo("pigmentDensity");
    renderer->keepTargets({"abstractionCtrl", "edges", "edgeCtrl", "bleeding", "edgeBlur"}); // read after
    renderFrame(scene, W, H);
    Image styl = renderer->readTarget("stylization"), abst = renderer->readTarget("abstractionCtrl");
    Image depth = renderer->readTarget("linearDepth"), edges = renderer->readTarget("edges");
    Image ectrl = renderer->readTarget("edgeCtrl");
    enableUpTo("separableV");
    renderFrame(scene, W, H);
    Image bleeding = renderer->readTarget("bleeding"), edgeBlur = renderer->readTarget("edgeBlur");

    std::vector<glm::vec4> colourMask = planes(styl), edgeIn = planes(edges);
    for (int i = 0; i < W * H; ++i) {
        colourMask[static_cast<size_t>(i)].a = abst.pixels[static_cast<size_t>(i) * 4 + 2];
        edgeIn[static_cast<size_t>(i)] = glm::vec4(edgeIn[static_cast<size_t>(i)].x);
    }
    SeparableRef ref{W, H, 5.0f, 0.0002f, 2.0f, 2.5f};
    std::vector<glm::vec4> bleedH, edgeH, bleedV, edgeV;
    ref.run(0, colourMask, edgeIn, depth, ectrl, bleedH, edgeH);
    // The V pass reads the H results; its width and tent blur the H pass's G and B (R passes through).
    ref.run(1, bleedH, edgeH, depth, ectrl, bleedV, edgeV);
    double maxBleed = 0.0, maxEdge = 0.0;
    int bled = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            size_t i = static_cast<size_t>(y * W + x);
            glm::vec4 g = pixel(bleeding, x, y), e = pixel(edgeBlur, x, y);
            maxBleed = std::max(maxBleed, static_cast<double>(glm::length(g - bleedV[i])));
            glm::vec4 de = glm::abs(e - edgeV[i]) / glm::max(glm::vec4(1.0f), glm::abs(edgeV[i]));
            maxEdge = std::max(maxEdge, static_cast<double>(std::max({de.x, de.y, de.z, de.w})));
            bled += bleedV[i].a > 0.05f;
        }
    std::printf(
        "separable vs CPU: bleeding max error %.5f, edgeBlur max relative error %.5f, %d bled pixels\n",
        maxBleed, maxEdge, bled);
    EXPECT_GT(bled, 50);
    EXPECT_LT(maxBleed, 6e-3); // the H result is stored as half floats between the passes
    EXPECT_LT(maxEdge, 6e-3);
}

TEST_F(Watercolor, EdgeDarkeningMatchesCpuReference) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "watercolor";
    scene.stylization.params["edgeDarkeningIntensity"] = 2.0;
    // Edge intensity control from -1 to +1 over the vertices.
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        if (scene.nodes[i].mesh < 0) continue;
        for (Primitive& prim : scene.meshes[static_cast<size_t>(scene.nodes[i].mesh)].primitives) {
            auto& v = prim.painted.ensure(ControlMap::Edge, prim.vertexCount());
            for (size_t k = 0; k < v.size(); ++k)
                v[k] = glm::vec3(-1.0f + 2.0f * static_cast<float>((k * 31) % 17) / 16.0f, 0.0f, 0.0f);
        }
    }
    enableUpTo("bleeding");
    renderFrame(scene, 80, 48);
    Image input = renderer->readTarget("stylization");
    enableUpTo("edgeDarkening");
    renderFrame(scene, 80, 48);
    Image out = renderer->readTarget("stylization"), blur = renderer->readTarget("edgeBlur");
    Image ctrl = renderer->readTarget("edgeCtrl"), bleed = renderer->readTarget("bleeding");
    Image depth = renderer->readTarget("linearDepth");
    const glm::vec3 paper(1.0f);
    const int r = 3;          // edgeDarkeningWidth (default) x render scale 1
    const float limit = 1.0f; // edgeDarkeningLimit (default)
    auto d = [&](int x, int y) {
        return depth.at(std::clamp(x, 0, depth.width - 1), std::clamp(y, 0, depth.height - 1), 0);
    };
    auto smooth = [](float a, float b, float x) {
        float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
        return t * t * (3.0f - 2.0f * t);
    };
    double maxErr = 0.0;
    int darkened = 0;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            glm::vec3 c = glm::clamp(glm::vec3(pixel(input, x, y)), 0.0f, 1.0f);
            float k = std::clamp(ctrl.at(x, y, 0), -10.0f, 10.0f);
            if (k > 0.0f) k *= 5.0f;
            float e = std::max(std::max(blur.at(x, y, 1), 0.0f) - 0.1f, 0.0f) * 2.0f * (1.0f + k);
            e *= std::clamp(5.0f * glm::length(c - paper), 0.0f, 1.0f);
            e *= std::clamp(1.0f - 3.0f * std::clamp(bleed.at(x, y, 3), 0.0f, 1.0f), 0.0f, 1.0f);
            if (e > 0.0f) {
                // Depth weighting: outside a nearer surface's silhouette (image rows run top-down here; the
                // four axes are symmetric in the flip).
                float outer = 0.0f, dc = d(x, y);
                const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
                for (const auto& dir : dirs) {
                    float ja = dc - d(x + dir[0] * r, y + dir[1] * r),
                          jb = dc - d(x - dir[0] * r, y - dir[1] * r);
                    outer = std::max(outer, smooth(0.005f, 0.02f, ja) *
                                                (1.0f - smooth(0.25f, 0.75f, -jb / std::max(ja, 1e-6f))));
                    outer = std::max(outer, smooth(0.005f, 0.02f, jb) *
                                                (1.0f - smooth(0.25f, 0.75f, -ja / std::max(jb, 1e-6f))));
                }
                e *= 1.0f - outer;
            }
            e = limit * (1.0f - std::exp(-std::max(e, 0.0f) / limit));
            float ex = 1.0f + e;
            for (int ch = 0; ch < 3; ++ch) {
                float expect = std::pow(std::max(c[ch], 1e-6f), ex);
                // Relative to the exponent's sensitivity: half-float inputs (edge blur ~1e-3 relative).
                double err = std::abs(expect - out.at(x, y, ch)) / (1.0 + std::abs(e));
                maxErr = std::max(maxErr, err);
                darkened += ch == 0 && expect < c[ch] - 0.02f;
            }
        }
    EXPECT_GT(darkened, 20);
    EXPECT_LT(maxErr, 4e-3);
}

TEST_F(Watercolor, EdgeDarkeningRisesWithIntensityAndIsNoneAtZero) {
    front = true;
    Scene scene;
    addObject(scene, "Sphere", makeSphere(1.0f, 48, 24), glm::vec3(0.4f, 0.6f, 0.8f), glm::vec3(0.0f));
    scene.stylization.style = "watercolor";
    enableUpTo("edgeDarkening");
    renderFrame(scene, 64, 64);
    Image blur = renderer->readTarget("edgeBlur");
    double silhouette[3] = {0, 0, 0};
    const double intensities[3] = {0.0, 1.0, 3.0};
    Image atZero;
    for (int i = 0; i < 3; ++i) {
        scene.stylization.params["edgeDarkeningIntensity"] = intensities[i];
        renderFrame(scene, 64, 64);
        Image styl = renderer->readTarget("stylization"), cov = renderer->readTarget("colour");
        if (i == 0) atZero = styl;
        int n = 0;
        for (int y = 0; y < styl.height; ++y)
            for (int x = 0; x < styl.width; ++x)
                if (cov.at(x, y, 3) > 0.5f && blur.at(x, y, 1) > 0.3f) {
                    silhouette[i] += lumaOf(glm::vec3(pixel(styl, x, y)));
                    ++n;
                }
        ASSERT_GT(n, 20);
        silhouette[i] /= n;
    }
    std::printf("silhouette luma at intensity 0/1/3: %.3f %.3f %.3f\n", silhouette[0], silhouette[1],
                silhouette[2]);
    EXPECT_LT(silhouette[1], silhouette[0] - 0.02);
    EXPECT_LT(silhouette[2], silhouette[1] - 0.02);
    // Intensity 0 is the pass's input unchanged.
    renderer->graph().setEnabled("edgeDarkening", false);
    scene.stylization.params["edgeDarkeningIntensity"] = 0.0;
    renderFrame(scene, 64, 64);
    Image without = renderer->readTarget("stylization");
    double maxDiff = 0.0;
    for (size_t i = 0; i < without.pixels.size(); ++i)
        maxDiff = std::max(maxDiff, static_cast<double>(std::abs(without.pixels[i] - atZero.pixels[i])));
    EXPECT_LT(maxDiff, 1e-3);
}

TEST_F(Watercolor, BleedingOnlyWherePaintedAndReachesTheRadius) {
    front = true;
    Scene scene;
    const int left = addObject(scene, "Painted", makeBox(glm::vec3(1.6f)), glm::vec3(0.8f, 0.2f, 0.2f),
                               glm::vec3(-1.8f, 0.0f, 0.0f));
    addObject(scene, "Unpainted", makeBox(glm::vec3(1.6f)), glm::vec3(0.8f, 0.2f, 0.2f),
              glm::vec3(1.8f, 0.0f, 0.0f));
    scene.stylization.style = "watercolor";
    scene.stylization.params["substrateDistortion"] = 0.0;
    paint(scene, left, ControlMap::Abstraction, glm::vec3(0.0f, 0.0f, 1.0f));
    const int radius = 6;
    scene.stylization.params["bleedingRadius"] = static_cast<double>(radius);
    enableUpTo("bleeding");
    renderFrame(scene, 128, 64);
    Image cov = renderer->readTarget("colour"), styl = renderer->readTarget("stylization");
    Image mask = renderer->readTarget("bleeding");
    dumpImage(styl, "bleeding");
    // Distance from each uncovered pixel to the nearest covered one (brute force: small image).
    auto distToCover = [&](int x, int y, int x0, int x1) {
        float best = 1e9f;
        for (int v = 0; v < cov.height; ++v)
            for (int u = x0; u < x1; ++u)
                if (cov.at(u, v, 3) > 0.5f)
                    best = std::min(best, std::hypot(static_cast<float>(u - x), static_cast<float>(v - y)));
        return best;
    };
    const int half = cov.width / 2;
    float reach = 0.0f;
    int unpaintedBled = 0;
    for (int y = 0; y < cov.height; ++y)
        for (int x = 0; x < cov.width; ++x) {
            if (cov.at(x, y, 3) > 0.5f) {
                if (x >= half) unpaintedBled += mask.at(x, y, 3) > 0.0f;
                continue;
            }
            bool bled = glm::length(glm::vec3(pixel(styl, x, y)) - glm::vec3(1.0f)) > 0.02f;
            if (x >= half) {
                unpaintedBled += bled || mask.at(x, y, 3) > 0.0f;
            } else if (bled) {
                reach = std::max(reach, distToCover(x, y, 0, half));
            }
        }
    std::printf("bleeding radius %d: colour reaches %.1f px beyond the silhouette\n", radius, reach);
    EXPECT_EQ(unpaintedBled, 0);
    EXPECT_GE(reach, 0.6f * radius);
    EXPECT_LE(reach, radius + 1.5f);
    // Twice the radius, about twice the reach.
    scene.stylization.params["bleedingRadius"] = 2.0 * radius;
    renderFrame(scene, 128, 64);
    styl = renderer->readTarget("stylization");
    float reach2 = 0.0f;
    for (int y = 0; y < cov.height; ++y)
        for (int x = 0; x < half; ++x)
            if (cov.at(x, y, 3) <= 0.5f &&
                glm::length(glm::vec3(pixel(styl, x, y)) - glm::vec3(1.0f)) > 0.02f)
                reach2 = std::max(reach2, distToCover(x, y, 0, half));
    std::printf("bleeding radius %d: colour reaches %.1f px\n", 2 * radius, reach2);
    EXPECT_GE(reach2, 1.5f * reach);
    EXPECT_LE(reach2, 2.0f * radius + 1.5f);
}

TEST_F(Watercolor, BleedingDoesNotCarryAFarObjectOverANearOne) {
    // A painted (bleeding) red wall far behind an unpainted blue sphere.
    front = true;
    Scene scene;
    const int wall = addObject(scene, "Wall", makeBox(glm::vec3(5.0f, 3.0f, 0.2f)),
                               glm::vec3(0.9f, 0.1f, 0.1f), glm::vec3(0.0f, 0.0f, -3.0f));
    addObject(scene, "Sphere", makeSphere(0.8f, 48, 24), glm::vec3(0.1f, 0.2f, 0.9f), glm::vec3(0.0f));
    scene.stylization.style = "watercolor";
    scene.stylization.params["substrateDistortion"] = 0.0;
    scene.stylization.params["bleedingRadius"] = 8.0;
    enableUpTo("bleeding");
    renderFrame(scene, 96, 64);
    Image before = renderer->readTarget("stylization"), depth = renderer->readTarget("linearDepth");
    paint(scene, wall, ControlMap::Abstraction, glm::vec3(0.0f, 0.0f, 1.0f));
    renderer->invalidateScene();
    renderFrame(scene, 96, 64);
    Image after = renderer->readTarget("stylization");
    // Sphere pixels: blue and nearer than the wall.
    float wallDepth = 0.0f;
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x)
            if (depth.at(x, y, 0) < 1.0f) wallDepth = std::max(wallDepth, depth.at(x, y, 0));
    int sphere = 0, changedSphere = 0, changedWall = 0;
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            glm::vec3 b(pixel(before, x, y)), a(pixel(after, x, y));
            bool isSphere = b.b > b.r + 0.2f && depth.at(x, y, 0) < wallDepth - 0.05f;
            float d = glm::length(a - b);
            if (isSphere) {
                ++sphere;
                changedSphere += d > 0.01f;
            } else if (depth.at(x, y, 0) < 1.0f) {
                changedWall += d > 0.01f;
            }
        }
    ASSERT_GT(sphere, 100);
    EXPECT_EQ(changedSphere, 0);
    EXPECT_GT(changedWall, 10); // the wall did bleed (its shading blurs)
}

TEST_F(Watercolor, BleedingOnCoplanarSurfacesFlowsIntoThePaintedWash) {
    // Two touching boxes, red and blue, whose front faces are coplanar; only the red one is painted to
    // bleed. The reference's roles: a painted pixel gathers its neighbours' colours (the red wash takes blue
    // near the seam), an unpainted one keeps its own (the blue box does not turn red).
    front = true;
    Scene scene;
    const int red = addObject(scene, "Red", makeBox(glm::vec3(1.6f)), glm::vec3(0.9f, 0.1f, 0.1f),
                              glm::vec3(-0.8f, 0.0f, 0.0f));
    addObject(scene, "Blue", makeBox(glm::vec3(1.6f)), glm::vec3(0.1f, 0.1f, 0.9f),
              glm::vec3(0.8f, 0.0f, 0.0f));
    scene.stylization.style = "watercolor";
    scene.stylization.params["substrateDistortion"] = 0.0;
    scene.stylization.params["bleedingRadius"] = 6.0;
    enableUpTo("bleeding");
    renderFrame(scene, 128, 64);
    Image before = renderer->readTarget("stylization");
    paint(scene, red, ControlMap::Abstraction, glm::vec3(0.0f, 0.0f, 1.0f));
    renderer->invalidateScene();
    renderFrame(scene, 128, 64);
    Image after = renderer->readTarget("stylization");
    dumpImage(after, "bleeding-coplanar");
    int redTookBlue = 0, blueTookRed = 0, redPixels = 0, bluePixels = 0;
    for (int y = 0; y < before.height; ++y)
        for (int x = 0; x < before.width; ++x) {
            glm::vec3 b(pixel(before, x, y)), a(pixel(after, x, y));
            if (b.r > b.b + 0.3f) {
                ++redPixels;
                redTookBlue += a.b > b.b + 0.05f;
            } else if (b.b > b.r + 0.3f) {
                ++bluePixels;
                blueTookRed += a.r > b.r + 0.02f;
            }
        }
    std::printf("coplanar bleeding: %d of %d red pixels took blue, %d of %d blue pixels took red\n",
                redTookBlue, redPixels, blueTookRed, bluePixels);
    ASSERT_GT(redPixels, 200);
    ASSERT_GT(bluePixels, 200);
    EXPECT_GT(redTookBlue, 20);
    EXPECT_EQ(blueTookRed, 0);
}

TEST_F(Watercolor, DryBrushShowsPaperWhereApplicationIsNegativeOnRoughPaper) {
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.2f, 0.35f, 0.6f));
    scene.stylization.params["substrateRoughness"] = 2.0;
    scene.stylization.params["handTremor"] = 0.0; // the tremor would move paper into the outlines
    paint(scene, n[0], ControlMap::Pigment, glm::vec3(0.0f, -0.6f, 0.0f));
    renderFrame(scene, 150, 50);
    Image cov = renderer->readTarget("colour"), styl = renderer->readTarget("stylization");
    dumpImage(styl, "drybrush");
    auto isPaper = [&](int x, int y) {
        return glm::length(glm::vec3(pixel(styl, x, y)) - glm::vec3(1.0f)) < 0.05f ? 1.0 : 0.0;
    };
    double painted = meanOverThird(cov, 0, isPaper), unpainted = meanOverThird(cov, 1, isPaper);
    std::printf("dry brush: paper shows on %.0f%% of the painted sphere, %.0f%% of the unpainted\n",
                100 * painted, 100 * unpainted);
    EXPECT_GT(painted, 0.08);
    EXPECT_GT(painted, 5.0 * unpainted);
    // A threshold of 20 (T = 0) turns dry brush off.
    scene.stylization.params["drybrushThreshold"] = 20.0;
    renderFrame(scene, 150, 50);
    styl = renderer->readTarget("stylization");
    EXPECT_LT(meanOverThird(cov, 0, isPaper), 2.0 * unpainted + 0.005);
}

TEST_F(Watercolor, DistortionMovesPixelsWhereSubstrateRIsPositiveNotAtMinusPointTwo) {
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.8f, 0.4f, 0.2f));
    scene.stylization.params["substrateRoughness"] = 2.0;
    scene.stylization.params["handTremor"] = 0.0; // the paper's distortion alone
    paint(scene, n[0], ControlMap::Substrate, glm::vec3(0.6f, 0.0f, 0.0f));
    paint(scene, n[2], ControlMap::Substrate, glm::vec3(-0.2f, 0.0f, 0.0f));
    renderFrame(scene, 150, 50);
    Image cov = renderer->readTarget("colour"), moved = renderer->readTarget("stylization");
    renderer->graph().setEnabled("substrateDistortion", false);
    renderFrame(scene, 150, 50);
    Image still = renderer->readTarget("stylization");
    auto diff = [&](int x, int y) {
        return static_cast<double>(
            glm::length(glm::vec3(pixel(moved, x, y)) - glm::vec3(pixel(still, x, y))));
    };
    double d[3];
    for (int i = 0; i < 3; ++i) d[i] = meanOverThird(cov, i, diff);
    std::printf("distortion mean change: +0.6 %.4f, 0 %.4f, -0.2 %.4f\n", d[0], d[1], d[2]);
    EXPECT_GT(d[0], 0.01);
    EXPECT_GT(d[0], 2.0 * d[1]);
    EXPECT_EQ(d[2], 0.0);
}

TEST_F(Watercolor, GapsShowPaperAndOverlapsDarkenAlongEdges) {
    front = true;
    Scene scene;
    int a = addObject(scene, "Back", makeSphere(1.0f, 48, 24), glm::vec3(0.9f, 0.8f, 0.2f),
                      glm::vec3(-0.6f, 0, 0));
    int b = addObject(scene, "Front", makeSphere(1.0f, 48, 24), glm::vec3(0.2f, 0.4f, 0.9f),
                      glm::vec3(0.6f, 0, 1));
    scene.stylization.style = "watercolor";
    enableUpTo("gapsOverlaps");
    auto measure = [&](float ctrl, int& paperPixels, double& lumaChange, int& changed) {
        for (int n : {a, b}) paint(scene, n, ControlMap::Edge, glm::vec3(0.0f, 0.0f, ctrl));
        renderer->invalidateScene();
        renderer->graph().setEnabled("gapsOverlaps", false);
        renderFrame(scene, 96, 64);
        Image before = renderer->readTarget("stylization");
        renderer->graph().setEnabled("gapsOverlaps", true);
        renderFrame(scene, 96, 64);
        Image after = renderer->readTarget("stylization"), cov = renderer->readTarget("colour");
        dumpImage(after, ctrl < 0 ? "gaps" : "overlaps");
        paperPixels = 0;
        changed = 0;
        lumaChange = 0.0;
        for (int y = 0; y < cov.height; ++y)
            for (int x = 0; x < cov.width; ++x) {
                if (cov.at(x, y, 3) <= 0.5f) continue;
                glm::vec3 c0(pixel(before, x, y)), c1(pixel(after, x, y));
                paperPixels +=
                    glm::length(c1 - glm::vec3(1.0f)) < 1e-3f && glm::length(c0 - glm::vec3(1.0f)) > 0.05f;
                lumaChange += lumaOf(c1) - lumaOf(c0);
                changed += glm::length(c1 - c0) > 0.01f;
            }
    };
    int paperGaps = 0, paperOverlaps = 0, paperNone = 0;
    double lumaGaps = 0, lumaOverlaps = 0, lumaNone = 0;
    int changedGaps = 0, changedOverlaps = 0, changedNone = 0;
    measure(-1.0f, paperGaps, lumaGaps, changedGaps);
    measure(1.0f, paperOverlaps, lumaOverlaps, changedOverlaps);
    measure(0.0f, paperNone, lumaNone, changedNone);
    std::printf("gaps: %d paper pixels (luma sum %+.2f); overlaps: %d changed (luma sum %+.2f); none: %d\n",
                paperGaps, lumaGaps, changedOverlaps, lumaOverlaps, changedNone);
    EXPECT_GT(paperGaps, 10);
    EXPECT_GT(lumaGaps, 1.0);
    EXPECT_EQ(paperOverlaps, 0);
    // Overlaps mix the two colours in RYB along the edges (darker than their mean), never paper: the object's
    // luma falls in sum (-33.65 over 1436 changed pixels measured on Mesa llvmpipe); a third of that is the
    // least allowed, so an overlap that lightens (> 0) or does nothing (0) fails.
    EXPECT_GT(changedOverlaps, 10);
    EXPECT_LT(lumaOverlaps, -10.0);
    EXPECT_EQ(changedNone, 0);
    EXPECT_EQ(paperNone, 0);
    EXPECT_EQ(lumaNone, 0.0);
}

TEST_F(Watercolor, RenderScaleHalfAndDoubleStayCloseToScaleOne) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "watercolor";
    // Some of every effect, so that the pixel-measured parameters matter.
    for (size_t i = 0; i < scene.nodes.size(); ++i)
        if (scene.nodes[i].name == "Sphere") {
            paint(scene, static_cast<int>(i), ControlMap::Abstraction, glm::vec3(0.0f, 0.0f, 1.0f));
            paint(scene, static_cast<int>(i), ControlMap::Edge, glm::vec3(1.0f, 0.5f, 0.0f));
        }
    scene.stylization.params["substrateShading"] = 0.0; // paper relief is per-pixel noise, not the look
    renderFrame(scene, 240, 160, 1.0f);
    Image ref = renderer->readTarget("output");
    const double minPsnr[2] = {24.0, 26.0};
    int i = 0;
    for (float s : {0.5f, 2.0f}) {
        renderFrame(scene, 240, 160, s);
        Image img = renderer->readTarget("output");
        ASSERT_EQ(img.width, ref.width);
        double p = psnr(img, ref);
        std::printf("render scale %.1f vs 1: PSNR %.2f dB\n", s, p);
        EXPECT_GT(p, minPsnr[i++]) << "scale " << s;
    }
}

// ---- issue 11: watercolor that reads as watercolor ---------------------------------------------------

namespace {

// Luma standard deviation of the paper relief on the painted pixels: lit output minus the unlit output
// times the flat paper's shade (which the relief modulates around).
double reliefStd(const Image& lit, const Image& unlit, const Image& cov, float flatShade, bool paint) {
    double s = 0.0, s2 = 0.0;
    int n = 0;
    for (int y = 0; y < lit.height; ++y)
        for (int x = 0; x < lit.width; ++x) {
            if ((cov.at(x, y, 3) > 0.5f) != paint) continue;
            double d =
                lumaOf(glm::vec3(pixel(lit, x, y))) - flatShade * lumaOf(glm::vec3(pixel(unlit, x, y)));
            s += d;
            s2 += d * d;
            ++n;
        }
    if (n == 0) return 0.0;
    double m = s / n;
    return std::sqrt(std::max(s2 / n - m * m, 0.0));
}

} // namespace

TEST_F(Watercolor, SubstrateLightingOnlyDarkensAndTheReliefIsGentleOnTheDefaultDemo) {
    Scene scene = makeDemoScene(); // every value at its default: shading 0.5, light from 180 deg
    renderFrame(scene, 200, 112);
    Image lit = renderer->readTarget("output"), cov = renderer->readTarget("colour");
    dumpImage(lit, "default_demo");
    ASSERT_TRUE(renderer->graph().setEnabled("substrateLighting", false));
    renderFrame(scene, 200, 112);
    Image unlit = renderer->readTarget("output");
    renderer->graph().setEnabled("substrateLighting", true);
    // Never brighter than without the relief.
    float brighter = 0.0f;
    for (size_t i = 0; i < lit.pixels.size(); ++i)
        if (i % 4 != 3) brighter = std::max(brighter, lit.pixels[i] - unlit.pixels[i]);
    EXPECT_LE(brighter, 1.5f / 255.0f);
    const float flat = 1.0f - std::pow(1.0f - 45.0f / 89.0f, 2.0f) * 0.5f;
    double paint = reliefStd(lit, unlit, cov, flat, true), paper = reliefStd(lit, unlit, cov, flat, false);
    std::printf("default demo: relief std %.4f on paint, %.4f on bare paper\n", paint, paper);
    EXPECT_LE(paint, 0.035);
    EXPECT_GT(paint, 0.005); // the paper still shows through the paint
}

TEST_F(Watercolor, PaintIsNeverLighterThanThePaper) {
    // Cream paper, brightened and contrasted paint, specular-free: after the colour adjustments the paint is
    // clamped to the paper, so no pixel of the finished image is lighter than the paper anywhere.
    Scene scene = makeDemoScene();
    const glm::vec3 paper(0.96f, 0.93f, 0.86f);
    scene.stylization.params["substrateColor"] = paper;
    scene.stylization.params["brightness"] = 1.25;
    scene.stylization.params["contrast"] = 1.4;
    scene.stylization.params["saturation"] = 0.2;
    for (bool wc : {true, false}) {
        scene.stylization.style = wc ? "watercolor" : "framework";
        renderFrame(scene, 160, 90);
        Image out = renderer->readTarget("output"), styl = renderer->readTarget("stylization");
        float over = 0.0f, overStyl = 0.0f;
        for (int y = 0; y < out.height; ++y)
            for (int x = 0; x < out.width; ++x)
                for (int c = 0; c < 3; ++c) {
                    over = std::max(over, out.at(x, y, c) - paper[c]);
                    overStyl = std::max(overStyl, styl.at(x, y, c) - paper[c]);
                }
        std::printf("%s: most above the paper: output %.4f, stylization %.4f\n",
                    scene.stylization.style.c_str(), over, overStyl);
        EXPECT_LE(over, 1.0f / 255.0f) << scene.stylization.style;
        EXPECT_LE(overStyl, 0.01f) << scene.stylization.style;
    }
}

TEST_F(Watercolor, ProceduralPaperMatchesAColdPressScanAndTiles) {
    // Real cold-press scan (issue 11): height std 0.106, slope std 0.045 (x) / 0.085 (y), horizontal mean
    // |dSlope| 0.031. The old procedural paper: 0.092 and 0.062.
    PaperStats cold = measurePaper(makeProceduralPaper(PaperKind::ColdPress));
    std::printf("cold press: height std %.4f, slope std %.4f / %.4f, mean |dSlope| x %.4f\n", cold.heightStd,
                cold.slopeStdX, cold.slopeStdY, cold.meanDSlopeX);
    EXPECT_NEAR(cold.heightStd, 0.106, 0.01);
    EXPECT_NEAR(cold.meanDSlopeX, 0.031, 0.005);
    EXPECT_NEAR(cold.slopeStdX, 0.045, 0.01);
    EXPECT_NEAR(cold.slopeStdY, 0.085, 0.01);
    // The kinds differ as real sheets do: hot press smoothest, rough deepest, canvas a regular weave.
    PaperStats hot = measurePaper(makeProceduralPaper(PaperKind::HotPress));
    PaperStats rough = measurePaper(makeProceduralPaper(PaperKind::Rough));
    PaperStats canvas = measurePaper(makeProceduralPaper(PaperKind::Canvas));
    std::printf("hot press %.4f / %.4f, rough %.4f / %.4f, canvas %.4f / %.4f (height std / mean |dSlope|)\n",
                hot.heightStd, hot.meanDSlopeX, rough.heightStd, rough.meanDSlopeX, canvas.heightStd,
                canvas.meanDSlopeX);
    EXPECT_LT(hot.heightStd, 0.6 * cold.heightStd);
    EXPECT_LT(hot.meanDSlopeX, 0.5 * cold.meanDSlopeX);
    EXPECT_GT(rough.heightStd, 1.2 * cold.heightStd);
    EXPECT_GT(canvas.meanDSlopeX, cold.meanDSlopeX);
    // Tileable: across the seam the height steps no more than inside the tile.
    for (PaperKind k : {PaperKind::ColdPress, PaperKind::HotPress, PaperKind::Rough, PaperKind::Canvas}) {
        Image p = makeProceduralPaper(k, 256);
        double seam = 0.0, inside = 0.0;
        for (int y = 0; y < p.height; ++y) {
            seam += std::abs(p.at(0, y, 2) - p.at(p.width - 1, y, 2));
            inside += std::abs(p.at(p.width / 2, y, 2) - p.at(p.width / 2 - 1, y, 2));
        }
        for (int x = 0; x < p.width; ++x) {
            seam += std::abs(p.at(x, 0, 2) - p.at(x, p.height - 1, 2));
            inside += std::abs(p.at(x, p.height / 2, 2) - p.at(x, p.height / 2 - 1, 2));
        }
        EXPECT_LT(seam, 1.5 * inside) << static_cast<int>(k);
    }
}

TEST_F(Watercolor, DistortionPlusOneFraysOutlinesAtSilhouettes) {
    // Distortion +1 painted: the paper eats into the outline (paint -> paper at the silhouette); near paint
    // is never dragged over the paper behind it (the reference's depth test).
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.7f, 0.3f, 0.2f));
    scene.stylization.params["handTremor"] = 0.0;
    scene.stylization.params["substrateRoughness"] = 2.0;
    paint(scene, n[0], ControlMap::Substrate, glm::vec3(1.0f, 0.0f, 0.0f));
    renderFrame(scene, 240, 80);
    Image moved = renderer->readTarget("stylization"), cov = renderer->readTarget("colour");
    renderer->graph().setEnabled("substrateDistortion", false);
    renderFrame(scene, 240, 80);
    Image still = renderer->readTarget("stylization");
    renderer->graph().setEnabled("substrateDistortion", true);
    auto isPaper = [](const Image& img, int x, int y) {
        return glm::length(glm::vec3(pixel(img, x, y)) - glm::vec3(1.0f)) < 0.03f;
    };
    int toPaper[3] = {0, 0, 0}, toPaint = 0;
    for (int y = 0; y < cov.height; ++y)
        for (int x = 0; x < cov.width; ++x) {
            bool a = isPaper(still, x, y), b = isPaper(moved, x, y);
            if (!a && b) ++toPaper[std::min(3 * x / cov.width, 2)];
            if (a && !b && cov.at(x, y, 3) < 0.5f) ++toPaint;
        }
    std::printf(
        "distortion +1: %d outline pixels turn to paper (unpainted twins: %d, %d); paper -> paint %d\n",
        toPaper[0], toPaper[1], toPaper[2], toPaint);
    EXPECT_GT(toPaper[0], 30);
    EXPECT_GT(toPaper[0], 2 * std::max(toPaper[1], 1)); // +1 is five times the global 1 px
    EXPECT_EQ(toPaint, 0);
}

TEST_F(Watercolor, HandTremorWobblesOutlinesAndAbstractionShapeScalesIt) {
    // abstraction.shape (G) = tremor amount: +1 twice the global tremor, -1 none. The warp is smooth, so
    // flat paint away from edges does not move.
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.3f, 0.5f, 0.8f));
    scene.stylization.params["substrateDistortion"] = 0.0;
    scene.stylization.params["handTremor"] = 3.0;
    paint(scene, n[0], ControlMap::Abstraction, glm::vec3(0.0f, 1.0f, 0.0f));
    paint(scene, n[2], ControlMap::Abstraction, glm::vec3(0.0f, -1.0f, 0.0f));
    renderFrame(scene, 240, 80);
    Image moved = renderer->readTarget("stylization"), cov = renderer->readTarget("colour");
    dumpImage(moved, "tremor");
    renderer->graph().setEnabled("substrateDistortion", false);
    renderFrame(scene, 240, 80);
    Image still = renderer->readTarget("stylization");
    renderer->graph().setEnabled("substrateDistortion", true);
    int changed[3] = {0, 0, 0};
    for (int y = 0; y < cov.height; ++y)
        for (int x = 0; x < cov.width; ++x) {
            // Only pixels of the sphere itself (painted there): the control is read where the pixel lands.
            if (cov.at(x, y, 3) < 0.5f) continue;
            changed[std::min(3 * x / cov.width, 2)] +=
                glm::length(glm::vec3(pixel(moved, x, y)) - glm::vec3(pixel(still, x, y))) > 0.05f;
        }
    std::printf("hand tremor: changed sphere pixels %d (+1), %d (0), %d (-1)\n", changed[0], changed[1],
                changed[2]);
    EXPECT_GT(changed[1], 10);
    EXPECT_GT(changed[0], changed[1]);
    EXPECT_EQ(changed[2], 0);
}

TEST_F(Watercolor, EdgeDarkeningIsCappedAndStaysInsideTheNearWash) {
    // A sphere in front of a coloured wall: darkening deepens the sphere's rim, never the wall beside it,
    // and no pixel goes beyond c^(1 + limit) however high the intensity.
    front = true;
    Scene scene;
    addObject(scene, "Wall", makeBox(glm::vec3(6.0f, 3.0f, 0.2f)), glm::vec3(0.8f, 0.7f, 0.4f),
              glm::vec3(0.0f, 0.0f, -2.0f));
    addObject(scene, "Sphere", makeSphere(1.0f, 48, 24), glm::vec3(0.3f, 0.5f, 0.8f), glm::vec3(0.0f));
    scene.stylization.style = "watercolor";
    scene.stylization.params["edgeDarkeningIntensity"] = 25.0;
    enableUpTo("bleeding");
    renderFrame(scene, 128, 64);
    Image before = renderer->readTarget("stylization"), depth = renderer->readTarget("linearDepth");
    enableUpTo("edgeDarkening");
    renderFrame(scene, 128, 64);
    Image after = renderer->readTarget("stylization");
    dumpImage(after, "edge_darkening_capped");
    float sphereDepth = 1.0f;
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) sphereDepth = std::min(sphereDepth, depth.at(x, y, 0));
    float wallDepth = depth.at(2, depth.height / 2, 0);
    int wallDarkened = 0, rimDarkened = 0;
    double worstExponent = 0.0;
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            glm::vec3 b(pixel(before, x, y)), a(pixel(after, x, y));
            bool wall = std::abs(depth.at(x, y, 0) - wallDepth) < 0.02f;
            bool darker = lumaOf(a) < lumaOf(b) - 0.02f;
            if (wall)
                wallDarkened += darker;
            else if (depth.at(x, y, 0) < wallDepth - 0.05f)
                rimDarkened += darker;
            for (int c = 0; c < 3; ++c)
                if (b[c] > 0.05f && b[c] < 0.95f && a[c] < b[c] - 1e-3f)
                    worstExponent = std::max(
                        worstExponent, static_cast<double>(std::log(std::max(a[c], 1e-6f)) / std::log(b[c])));
        }
    std::printf("edge darkening at intensity 25: rim %d pixels darker, wall %d; largest exponent %.3f\n",
                rimDarkened, wallDarkened, worstExponent);
    (void)sphereDepth;
    EXPECT_GT(rimDarkened, 20);
    EXPECT_LE(wallDarkened, rimDarkened / 10);
    EXPECT_LE(worstExponent, 2.0 + 0.02); // 1 + edgeDarkeningLimit (1) and half-float rounding
}

TEST_F(Watercolor, DryBrushCurveShowsPaperOverAUsableSpan) {
    // Application from 0 to -1 on a sphere: the share of paper rises steadily; 5..95 % (or up to the
    // share at -1) over at least 0.4 of the range; -1 still leaves paint on the peaks.
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.2f, 0.35f, 0.6f));
    scene.stylization.params["handTremor"] = 0.0;
    scene.stylization.params["substrateDistortion"] = 0.0;
    std::vector<double> share;
    for (int i = 0; i <= 10; ++i) {
        float a = -0.1f * static_cast<float>(i);
        paint(scene, n[1], ControlMap::Pigment, glm::vec3(0.0f, a, 0.0f));
        renderer->invalidateScene();
        renderFrame(scene, 150, 50);
        Image cov = renderer->readTarget("colour"), styl = renderer->readTarget("stylization");
        if (i == 5) dumpImage(styl, "drybrush_half");
        share.push_back(meanOverThird(cov, 1, [&](int x, int y) {
            return glm::length(glm::vec3(pixel(styl, x, y)) - glm::vec3(1.0f)) < 0.05f ? 1.0 : 0.0;
        }));
    }
    std::printf("dry brush: paper share at application 0..-1:");
    for (double s : share) std::printf(" %.0f%%", 100 * s);
    std::printf("\n");
    double first = -1.0, last = -1.0;
    for (size_t i = 0; i < share.size(); ++i) {
        if (i > 0) {
            EXPECT_GE(share[i], share[i - 1] - 0.01) << i;
        }
        if (share[i] >= 0.05 && first < 0.0) first = 0.1 * static_cast<double>(i);
        if (share[i] <= 0.95) last = 0.1 * static_cast<double>(i);
    }
    EXPECT_LT(share[1], 0.05);  // -0.1: barely any
    EXPECT_GT(share[10], 0.6);  // -1: mostly paper ...
    EXPECT_LT(share[10], 0.99); // ... but not erased
    ASSERT_GE(first, 0.0);
    EXPECT_GE(last - first, 0.4);
}

TEST_F(Watercolor, SceneControlsAreAddedToEveryPainterlyObject) {
    // A style preset's controls: an offset and a NoiseFX per channel, added to N + M + P on every painterly
    // object (not on the bare paper).
    Scene scene = makeDemoScene();
    const int density = ControlChannel{ControlMap::Pigment, 2}.index();
    scene.stylization.controls.offset[static_cast<size_t>(density)] = 0.5f;
    renderFrame(scene, 96, 54);
    Image ctrl = renderer->readTarget("pigmentCtrl"), cov = renderer->readTarget("colour");
    for (int y = 0; y < ctrl.height; ++y)
        for (int x = 0; x < ctrl.width; ++x)
            EXPECT_NEAR(ctrl.at(x, y, 2), cov.at(x, y, 3) > 0.5f ? 0.5f : 0.0f, 1e-3f) << x << "," << y;
    NoiseFx& fx = scene.stylization.controls.noise[static_cast<size_t>(density)];
    fx.enabled = true;
    fx.space = NoiseSpace::World;
    fx.scale = 2.0f;
    fx.intensity = 0.4f;
    renderFrame(scene, 96, 54);
    ctrl = renderer->readTarget("pigmentCtrl");
    float lo = 1e9f, hi = -1e9f;
    for (int y = 0; y < ctrl.height; ++y)
        for (int x = 0; x < ctrl.width; ++x)
            if (cov.at(x, y, 3) > 0.5f) {
                lo = std::min(lo, ctrl.at(x, y, 2));
                hi = std::max(hi, ctrl.at(x, y, 2));
            }
    std::printf("density offset 0.5 + noise 0.4: %.3f .. %.3f\n", lo, hi);
    EXPECT_GT(hi - lo, 0.3f);
    EXPECT_GE(lo, 0.5f - 0.4f - 1e-3f);
    EXPECT_LE(hi, 0.5f + 0.4f + 1e-3f);
}

TEST_F(Watercolor, EveryDeclaredChannelChangesTheRenderAndTheUnusedOnesAreListed) {
    // Two twin spheres in front of a coloured wall; each channel painted +1 and -1 on the left twin.
    // Bleeding has nothing to take away where nothing bleeds, so its -1 is measured with a scene-wide bleed
    // offset of 0.5 (a wet-on-wet preset): -1 then keeps the painted twin dry.
    Scene scene;
    const int left = twinSpheres(scene);
    const int bleedIndex = ControlChannel{ControlMap::Abstraction, 2}.index();
    sweepChannels(scene, left, [&](int i, float v) {
        scene.stylization.controls = {};
        if (i == bleedIndex && v < 0.0f) scene.stylization.controls.offset[static_cast<size_t>(i)] = 0.5f;
    });
}
