// Charcoal style passes: pass order and finite targets, CPU references (offset spread, blend blur, mixing,
// dry media) from the same frame's read-back inputs, semantic tests (smudging only where abstraction.R is
// painted, contour rises with edge.G, dry media shows more paper as the threshold drops, offsets above 1 kept
// at 8-bit precision), and extremes (controls of +-10, parameters at and beyond their limits) with no
// NaN/Inf.
#include "metrics/image_metrics.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/quality.h"
#include "style/style.h"
#include "style_fixture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace easel;
using namespace easel::testing;

namespace {

const char* const kCharcoalPasses[] = {"offset",    "offsetTiles", "tilesH",   "tilesV",   "offsetH",
                                       "offsetV",   "blurH",       "blurV",    "mixing",   "edgeBlurH",
                                       "edgeBlurV", "edgeFilter",  "dryMedia", "smudging", "pigmentDensity"};

// Paints every object of the scene with a per-vertex pattern in one map.
template <class F> void paintAll(Scene& scene, ControlMap map, F valueOf) {
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        if (scene.nodes[i].mesh < 0) continue;
        for (Primitive& prim : scene.meshes[static_cast<size_t>(scene.nodes[i].mesh)].primitives) {
            auto& v = prim.painted.ensure(map, prim.vertexCount());
            for (size_t k = 0; k < v.size(); ++k) v[k] = valueOf(scene.nodes[i].name, k);
        }
    }
}

void dump(const Image& img, const std::string& name) {
    dumpImage(img, "charcoal-" + name);
}

class Charcoal : public StyleTest {
  protected:
    Charcoal() : StyleTest("charcoal", {std::begin(kCharcoalPasses), std::end(kCharcoalPasses)}, true) {}
};

} // namespace

TEST_F(Charcoal, AllPassesRunInOrderAndEveryTargetIsFinite) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "charcoal";
    renderer->setTargetSharing(false); // every target is read after the frame
    renderFrame(scene, 96, 64);
    expectStylePassesInOrder("antiAliasing");
    for (const char* t : {"offset", "offsetTiles", "blend", "edgeBlur", "edgeBlurControl"})
        EXPECT_NE(renderer->graph().target(t), nullptr) << t;
    for (const auto& t : renderer->graph().targets())
        EXPECT_TRUE(allFinite(renderer->readTarget(t.name))) << t.name;
    Image ch = renderer->readTarget("stylization");
    scene.stylization.style = "framework";
    renderFrame(scene, 96, 64);
    Image fw = renderer->readTarget("stylization");
    double diff = 0.0;
    for (size_t i = 0; i < ch.pixels.size(); ++i) diff += std::abs(ch.pixels[i] - fw.pixels[i]);
    EXPECT_GT(diff / static_cast<double>(ch.pixels.size()), 0.01); // dry media alone changes the objects
}

// The offset spread (H then V) against a CPU version of the full 81-tap loop on the read-back offset pass
// output: the tile grid that skips the loop where nothing is in reach must never skip a pixel that the full
// loop would change.
TEST_F(Charcoal, OffsetSpreadMatchesCpuReferenceAndTheTileGridMissesNothing) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "charcoal";
    // Mixing on the sphere only, smudging varied on the box: small painted islands with wide empty margins.
    paintAll(scene, ControlMap::Abstraction, [](const std::string& name, size_t k) {
        float smudge = name == "Box" ? 0.2f + 0.8f * static_cast<float>(k % 5) / 4.0f : 0.0f;
        return glm::vec3(smudge, 0.0f, name == "Sphere" ? 0.6f : 0.0f);
    });
    const int W = 300, H = 168; // tile cells of 3 px: the grid's reduce and dilation are exercised
    enableUpTo("offset");
    renderFrame(scene, W, H);
    Image off0 = renderer->readTarget("offset"), depth = renderer->readTarget("linearDepth");
    enableUpTo("offsetV");
    renderFrame(scene, W, H);
    Image off = renderer->readTarget("offset");
    const int reach = 40;
    const float S = 15.0f;
    auto spread = [&](const std::vector<glm::vec2>& in, int dir) {
        std::vector<glm::vec2> out(in.size());
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                glm::vec2 d = in[static_cast<size_t>(y * W + x)];
                float dd = depth.at(x, y, 0), dstC = std::min(std::max(d.x, d.y), 2.0f);
                glm::vec2 sum = d;
                float ws = 1.0f;
                for (int a = -reach; a <= reach; ++a) {
                    if (a == 0) continue;
                    int qx = std::clamp(dir == 0 ? x + a : x, 0, W - 1),
                        qy = std::clamp(dir == 0 ? y : y + a, 0, H - 1);
                    glm::vec2 s = in[static_cast<size_t>(qy * W + qx)];
                    float c = std::max(dstC, std::min(std::max(s.x, s.y), 2.0f)), sg = S * (1.0f + c);
                    float w = std::exp(-static_cast<float>(a * a) / (2.0f * sg * sg));
                    bool carries = s.x > 0.0f || s.y > 0.0f;
                    bool behind = depth.at(qx, qy, 0) - 0.02f > dd;
                    sum += w * ((carries && !behind) ? s : d);
                    ws += w;
                }
                out[static_cast<size_t>(y * W + x)] = sum / ws;
            }
        return out;
    };
    std::vector<glm::vec2> in(static_cast<size_t>(W * H));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) in[static_cast<size_t>(y * W + x)] = {off0.at(x, y, 0), off0.at(x, y, 1)};
    std::vector<glm::vec2> ref = spread(spread(in, 0), 1);
    double maxErr = 0.0;
    int spreadPixels = 0, painted = 0, unflagged = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            glm::vec2 r = ref[static_cast<size_t>(y * W + x)];
            maxErr = std::max({maxErr, static_cast<double>(std::abs(r.x - off.at(x, y, 0))),
                               static_cast<double>(std::abs(r.y - off.at(x, y, 1)))});
            painted +=
                in[static_cast<size_t>(y * W + x)].x > 0.0f || in[static_cast<size_t>(y * W + x)].y > 0.0f;
            if (r.x > 1e-4f || r.y > 1e-4f) {
                ++spreadPixels;
                unflagged += off.at(x, y, 2) <= 0.0f;
            }
        }
    std::printf("offset spread: %d painted, %d reached pixels of %d, max error %.2e\n", painted, spreadPixels,
                W * H, maxErr);
    EXPECT_GT(painted, 100);
    EXPECT_GT(spreadPixels, painted + 200); // it spreads beyond the painted polygons
    EXPECT_LT(spreadPixels, W * H);         // ... but not everywhere: the skip is exercised
    EXPECT_EQ(unflagged, 0);
    EXPECT_LT(maxErr, 3e-3); // half-float targets
}

// The blend blur (at most 25 bilinear taps per direction) against the full per-pixel Gaussian on the CPU.
TEST_F(Charcoal, BlendBlurIsCloseToTheFullGaussian) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "charcoal";
    paintAll(scene, ControlMap::Abstraction, [](const std::string&, size_t k) {
        return glm::vec3(0.0f, 0.0f, 0.2f * static_cast<float>(k % 6));
    });
    const int W = 192, H = 108;
    enableUpTo("offsetV");
    renderFrame(scene, W, H);
    Image styl = renderer->readTarget("stylization"), off = renderer->readTarget("offset");
    enableUpTo("blurV");
    renderFrame(scene, W, H);
    Image blend = renderer->readTarget("blend");
    auto blur = [&](const std::vector<glm::vec3>& in, int dir) {
        std::vector<glm::vec3> out(in.size());
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                float r = (2.0f - std::clamp(off.at(x, y, 0), 0.0f, 1.0f)) * 30.0f, sg = 0.5f * r;
                glm::vec3 s(0.0f);
                float ws = 0.0f;
                for (int a = -static_cast<int>(r); a <= static_cast<int>(r); ++a) {
                    int qx = std::clamp(dir == 0 ? x + a : x, 0, W - 1),
                        qy = std::clamp(dir == 0 ? y : y + a, 0, H - 1);
                    float w = std::exp(-static_cast<float>(a * a) / (2.0f * sg * sg));
                    s += w * in[static_cast<size_t>(qy * W + qx)];
                    ws += w;
                }
                out[static_cast<size_t>(y * W + x)] = s / ws;
            }
        return out;
    };
    std::vector<glm::vec3> in(static_cast<size_t>(W * H));
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) in[static_cast<size_t>(y * W + x)] = glm::vec3(pixel(styl, x, y));
    std::vector<glm::vec3> ref = blur(blur(in, 0), 1);
    double maxErr = 0.0, sumErr = 0.0;
    int n = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            if (off.at(x, y, 2) <= 0.0f) continue; // not needed there: blend holds the unblurred image
            glm::vec3 d = glm::abs(ref[static_cast<size_t>(y * W + x)] - glm::vec3(pixel(blend, x, y)));
            double e = std::max({d.x, d.y, d.z});
            maxErr = std::max(maxErr, e);
            sumErr += e;
            ++n;
        }
    ASSERT_GT(n, W * H / 2);
    std::printf("blend blur vs full Gaussian: max error %.4f, mean %.5f over %d pixels\n", maxErr, sumErr / n,
                n);
    EXPECT_LT(maxErr, 0.03);
    EXPECT_LT(sumErr / n, 0.004);
}

TEST_F(Charcoal, MixingMatchesCpuReferenceAndOnlyDarkens) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "charcoal";
    paintAll(scene, ControlMap::Abstraction, [](const std::string&, size_t k) {
        return glm::vec3(0.0f, 0.0f, -0.5f + 1.5f * static_cast<float>((k * 7919) % 101) / 100.0f);
    });
    const int W = 96, H = 60;
    enableUpTo("blurV");
    renderFrame(scene, W, H);
    Image input = renderer->readTarget("stylization"), blend = renderer->readTarget("blend");
    Image off = renderer->readTarget("offset");
    enableUpTo("mixing");
    renderFrame(scene, W, H);
    Image out = renderer->readTarget("stylization");
    double maxErr = 0.0;
    int mixed = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            glm::vec3 c(pixel(input, x, y)), b(pixel(blend, x, y)), expect = c;
            float m = std::clamp(off.at(x, y, 0), 0.0f, 10.0f);
            if (m > 0.0f) {
                float k = std::clamp(m * std::pow(3.0f, m + 1.0f), 0.0f, 1.0f);
                glm::vec3 mixedColour = c + (b - c) * k;
                if (lumaOf(mixedColour) < lumaOf(c)) expect = mixedColour;
            }
            glm::vec3 got(pixel(out, x, y));
            mixed += glm::length(got - c) > 0.02f;
            EXPECT_LE(lumaOf(got), lumaOf(c) + 1e-3f);
            maxErr = std::max(maxErr, static_cast<double>(glm::length(got - expect)));
        }
    std::printf("mixing: %d pixels changed, max error %.2e\n", mixed, maxErr);
    EXPECT_GT(mixed, 100);
    EXPECT_LT(maxErr, 3e-3);
}

TEST_F(Charcoal, DryMediaMatchesCpuReference) {
    Scene scene = makeDemoScene();
    scene.stylization.style = "charcoal";
    scene.stylization.params["saturation"] = 0.0;
    scene.stylization.params["substrateRoughness"] = 1.35;
    scene.stylization.params["dryMediaThreshold"] = 0.4;
    const glm::vec3 paper(0.95f, 0.92f, 0.86f);
    scene.stylization.params["substrateColor"] = paper;
    paintAll(scene, ControlMap::Pigment, [](const std::string&, size_t k) {
        return glm::vec3(0.0f, -1.0f + 2.0f * static_cast<float>((k * 7919) % 101) / 100.0f, 0.0f);
    });
    const int W = 96, H = 60;
    enableUpTo("edgeFilter");
    renderer->keepTargets({"pigmentCtrl"}); // read after the frame
    renderFrame(scene, W, H);
    Image input = renderer->readTarget("stylization"), sub = renderer->readTarget("substrate");
    Image pig = renderer->readTarget("pigmentCtrl");
    enableUpTo("dryMedia");
    renderFrame(scene, W, H);
    Image out = renderer->readTarget("stylization");
    double maxErr = 0.0;
    int toPaper = 0, deposit = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            glm::vec3 c = glm::clamp(glm::vec3(pixel(input, x, y)), 0.0f, 1.0f), expect = c;
            glm::vec3 dp = glm::abs(c - paper);
            if (std::max({dp.x, dp.y, dp.z}) >= 1e-3f) {
                float h = sub.at(x, y, 2), app = std::clamp(lumaOf(c) - pig.at(x, y, 1), 0.0f, 1.0f);
                float d = h - app + (0.4f - 0.5f);
                if (d >= 0.0f) {
                    ++deposit;
                    for (int i = 0; i < 3; ++i) expect[i] = std::pow(std::max(c[i], 1e-6f), 1.0f + 2.0f * d);
                } else {
                    ++toPaper;
                    expect = c + (paper - c) * std::clamp(-2.5f * d, 0.0f, 1.0f);
                }
            }
            maxErr = std::max(maxErr, static_cast<double>(glm::length(glm::vec3(pixel(out, x, y)) - expect)));
        }
    std::printf("dry media: %d deposit, %d paper-side pixels, max error %.2e\n", deposit, toPaper, maxErr);
    EXPECT_GT(deposit, 100);
    EXPECT_GT(toPaper, 100);
    EXPECT_LT(maxErr, 3e-3);
}

TEST_F(Charcoal, SmudgingMovesDarkIntoLightOnlyWhereAbstractionRIsPainted) {
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.15f));
    scene.stylization.params["saturation"] = 0.0;         // greyscale, like the preset
    scene.stylization.params["substrateRoughness"] = 0.0; // flat paper: the smudge alone changes the light
    const int W = 240, H = 80;
    renderFrame(scene, W, H);
    Image before = renderer->readTarget("stylization"), cov = renderer->readTarget("colour");
    paint(scene, n[0], ControlMap::Abstraction, glm::vec3(1.0f, 0.0f, 0.0f));
    renderFrame(scene, W, H);
    Image after = renderer->readTarget("stylization");
    dump(before, "smudge-before");
    dump(after, "smudge-after");
    // Light pixels (bare paper) within the left third that the smudge darkened; and any change elsewhere.
    int darkenedLight = 0, lightenedLight = 0;
    double otherChange = 0.0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            float l0 = lumaOf(glm::vec3(pixel(before, x, y))), l1 = lumaOf(glm::vec3(pixel(after, x, y)));
            if (x < W / 3) {
                if (cov.at(x, y, 3) < 0.5f && l0 > 0.8f) {
                    darkenedLight += l1 < l0 - 0.05f;
                    lightenedLight += l1 > l0 + 1e-3f;
                }
            } else if (x >= W / 2) {
                otherChange = std::max(otherChange, static_cast<double>(std::abs(l1 - l0)));
            }
        }
    std::printf("smudging +1: %d paper pixels around the painted sphere darkened, largest change on the "
                "unpainted right half %.4f\n",
                darkenedLight, otherChange);
    EXPECT_GT(darkenedLight, 60);
    EXPECT_EQ(lightenedLight, 0);
    EXPECT_LT(otherChange, 1e-3);
}

// Every charcoal quality level renders at precision "8bit", where 0..1 targets are stored in 8 bits. The
// offset controls are read as 0..10 and widen the spread beyond 1, so the offset target must keep its
// declared half floats there: smudging 3 gives the same offsets and the same picture as declared targets.
TEST_F(Charcoal, OffsetControlsAboveOneSurviveEightBitTargets) {
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.15f));
    scene.stylization.params["substrateRoughness"] = 0.0;
    paint(scene, n[0], ControlMap::Abstraction, glm::vec3(3.0f, 0.0f, 0.0f));
    renderer->setTargetSharing(false);
    const int W = 240, H = 80;
    auto frameAt = [&](TargetPrecision p) {
        RenderQuality q;
        q.precision = p;
        renderer->setQuality(q);
        renderFrame(scene, W, H);
        return std::make_pair(renderer->readTarget("offset"), renderer->readTarget("output"));
    };
    const auto [declaredOffset, declaredOut] = frameAt(TargetPrecision::Declared);
    const auto [lowOffset, lowOut] = frameAt(TargetPrecision::Low);
    float largest = 0.0f, maxDiff = 0.0f;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            largest = std::max(largest, declaredOffset.at(x, y, 1));
            maxDiff = std::max(maxDiff, std::abs(lowOffset.at(x, y, 1) - declaredOffset.at(x, y, 1)));
        }
    dump(declaredOut, "smudge3-declared");
    dump(lowOut, "smudge3-8bit");
    const double db = psnr(lowOut, declaredOut);
    std::printf("smudging 3 at 8bit: largest offset.g %.3f, largest difference %.4f, output %.2f dB\n",
                largest, maxDiff, db);
    EXPECT_GT(largest, 2.9f);
    EXPECT_LT(maxDiff, 0.01f);
    EXPECT_GE(db, 40.0);
}

TEST_F(Charcoal, ContourStrengthensWithEdgeG) {
    front = true;
    Scene scene;
    auto n = threeSpheres(scene, glm::vec3(0.75f));
    scene.stylization.params["saturation"] = 0.0; // greyscale, like the preset
    scene.stylization.params["substrateRoughness"] = 0.0;
    const int W = 240, H = 80;
    renderFrame(scene, W, H);
    Image before = renderer->readTarget("stylization");
    paint(scene, n[0], ControlMap::Edge, glm::vec3(0.0f, 1.0f, 0.0f));
    paint(scene, n[1], ControlMap::Edge, glm::vec3(0.0f, 0.4f, 0.0f));
    paint(scene, n[2], ControlMap::Edge, glm::vec3(0.0f, -1.0f, 0.0f));
    renderFrame(scene, W, H);
    Image after = renderer->readTarget("stylization");
    dump(after, "contour");
    double dark[3] = {0, 0, 0};
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            dark[x * 3 / W] += std::max(0.0f, lumaOf(glm::vec3(pixel(before, x, y))) -
                                                  lumaOf(glm::vec3(pixel(after, x, y))));
    std::printf("contour darkening (sum of luma lost) at edge.G 1 / 0.4 / -1: %.1f %.1f %.1f\n", dark[0],
                dark[1], dark[2]);
    EXPECT_GT(dark[0], 1.5 * dark[1]);
    EXPECT_GT(dark[1], 5.0);
    EXPECT_LT(dark[2], 1e-3);
}

TEST_F(Charcoal, DryMediaShowsMorePaperAsTheThresholdDropsOnRoughPaper) {
    front = true;
    Scene scene;
    threeSpheres(scene, glm::vec3(0.45f));
    scene.stylization.params["saturation"] = 0.0; // greyscale, like the preset
    scene.stylization.params["substrateRoughness"] = 1.35;
    const int W = 240, H = 80;
    double previous = -1.0;
    for (double t : {1.0, 0.75, 0.5, 0.25, 0.0}) {
        scene.stylization.params["dryMediaThreshold"] = t;
        renderFrame(scene, W, H);
        Image styl = renderer->readTarget("stylization"), cov = renderer->readTarget("colour");
        int n = 0, paperPx = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                if (cov.at(x, y, 3) < 0.5f) continue;
                ++n;
                paperPx += lumaOf(glm::vec3(pixel(styl, x, y))) > 0.9f;
            }
        double share = static_cast<double>(paperPx) / std::max(n, 1);
        std::printf("dry media threshold %.2f: paper on %.1f %% of the spheres\n", t, 100.0 * share);
        if (t == 0.5) dump(styl, "dry-media");
        EXPECT_GT(share, previous + 0.03) << "threshold " << t;
        previous = share;
    }
    EXPECT_GT(previous, 0.5); // threshold 0: mostly paper
}
