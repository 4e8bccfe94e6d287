// The cross-style control table (the paper's Table 1): one painted scene in every registered style. For
// every control channel a style declares, two twins are painted +1 and -1 (a third stays unpainted) and the
// render is compared with the unpainted scene, third by third; the expectation is data (kTable below), keyed
// by style and channel, so a new style is covered by adding its rows. A style that declares a used channel
// with no row, a row for a channel its style marks unused, and an unused channel that changes the image all
// fail.
#include "gpu_fixture.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/style.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace easel;
using namespace easel::testing;

namespace {

// What painting a channel does, measured on the twin's third of the image against the unpainted render.
enum class Expect {
    Darker,         // mean luma of the object's pixels falls by > 0.02
    Lighter,        // ... rises by > 0.02
    MorePaper,      // share of the object's pixels within 0.05 of the paper colour rises by > 3 points
    DarkerRim,      // mean luma of the object's rim (within 3 px of its silhouette) falls by > 0.02
    SofterEdges,    // mean luma gradient across the silhouette falls below 0.9 x
    SharperEdges,   // ... rises above 1.05 x
    SpreadsOutside, // > 30 paper pixels around the object darken by > 0.05
    Changed,        // at least kChangedPixels pixels change by > 3/255
    Slight,         // some pixel changes by > 3/255 (only where the change removes a sub-pixel default)
    Unchanged,      // no pixel changes by more than 2/255
};

const char* expectName(Expect e) {
    switch (e) {
    case Expect::Darker:
        return "darker";
    case Expect::Lighter:
        return "lighter";
    case Expect::MorePaper:
        return "more paper";
    case Expect::DarkerRim:
        return "darker rim";
    case Expect::SofterEdges:
        return "softer edges";
    case Expect::SharperEdges:
        return "sharper edges";
    case Expect::SpreadsOutside:
        return "spreads outside";
    case Expect::Changed:
        return "changed";
    case Expect::Slight:
        return "slight";
    case Expect::Unchanged:
        return "unchanged";
    }
    return "?";
}

struct Row {
    const char* style;
    const char* channel; // canonical name, e.g. "pigment.density"
    Expect plus, minus;  // painted +1, painted -1
};

// The table. Shared semantics first (density, application, edge intensity, blending / abstraction), then
// each style's other used channels.
const Row kTable[] = {
    {"watercolor", "pigment.density", Expect::Darker, Expect::Lighter},
    {"watercolor", "pigment.application", Expect::Darker, Expect::MorePaper}, // granulation / dry brush
    {"watercolor", "edge.intensity", Expect::Darker, Expect::Lighter}, // edge darkening (the wash's edges)
    {"watercolor", "abstraction.blending", Expect::SpreadsOutside, Expect::Unchanged}, // bleeding
    {"watercolor", "pigment.variation", Expect::Changed, Expect::Changed},             // hue shift
    // -1: none. The default distortion (1 px x 5 x 0.2: at most one pixel) is so slight that removing it
    // changes a pixel or two of the twin (1 measured on Mesa llvmpipe); +1 against -1 below tells them apart.
    {"watercolor", "substrate.distortion", Expect::Changed, Expect::Slight},
    {"watercolor", "edge.width", Expect::Changed, Expect::Changed},
    {"watercolor", "edge.transition", Expect::Changed, Expect::MorePaper}, // overlaps / gaps
    {"watercolor", "abstraction.shape", Expect::Changed, Expect::Changed}, // hand tremor; -1: none
    {"oil", "pigment.density", Expect::Darker, Expect::Lighter},           // thick / thin paint
    {"oil", "pigment.application", Expect::Unchanged, Expect::MorePaper},  // full load already / dry brush
    {"oil", "pigment.variation", Expect::Changed, Expect::Changed},        // hue shift
    {"oil", "substrate.distortion", Expect::Changed, Expect::Changed},     // canvas distortion
    {"oil", "edge.transition", Expect::Changed, Expect::MorePaper},        // overlaps / gaps
    {"oil", "abstraction.detail", Expect::Changed, Expect::Changed},       // stroke width
    {"oil", "abstraction.shape", Expect::Changed, Expect::Changed},        // stroke fidelity
    {"oil", "abstraction.blending", Expect::Changed, Expect::Changed},     // stroke length
    {"charcoal", "pigment.density", Expect::Darker, Expect::Lighter},
    {"charcoal", "pigment.application", Expect::Darker, Expect::MorePaper},          // pressure
    {"charcoal", "edge.intensity", Expect::SofterEdges, Expect::SharperEdges},       // edge softening
    {"charcoal", "abstraction.blending", Expect::SpreadsOutside, Expect::Unchanged}, // mixing
    {"charcoal", "abstraction.detail", Expect::SpreadsOutside, Expect::Unchanged},   // smudging
    {"charcoal", "edge.width", Expect::DarkerRim, Expect::Unchanged},                // contour
};

const Row* findRow(const std::string& style, const std::string& channel) {
    for (const Row& r : kTable)
        if (style == r.style && channel == r.channel) return &r;
    return nullptr;
}

float lumaOf(glm::vec4 c) {
    return glm::dot(glm::vec3(c), glm::vec3(0.241f, 0.691f, 0.068f));
}

constexpr int kW = 240, kH = 80;

// Three identical mid-grey-blue spheres side by side, one per third of the image, straight on; returns their
// node indices.
std::array<int, 3> twins(Scene& scene) {
    std::array<int, 3> n{};
    const float xs[3] = {-3.0f, 0.0f, 3.0f}; // gaps of one radius: no sphere crosses a third
    const char* names[3] = {"Plus", "Unpainted", "Minus"};
    for (int i = 0; i < 3; ++i)
        n[static_cast<size_t>(i)] = addObject(scene, names[i], makeSphere(1.0f, 48, 24),
                                              glm::vec3(0.35f, 0.45f, 0.6f), glm::vec3(xs[i], 0.0f, 0.0f));
    return n;
}

ViewCamera frontView(const Scene& scene) {
    return easel::testing::frontView(scene, kW, kH);
}

void paint(Scene& scene, int node, ControlChannel ch, float v) {
    Mesh& mesh = scene.meshes[static_cast<size_t>(scene.nodes[static_cast<size_t>(node)].mesh)];
    for (Primitive& prim : mesh.primitives) {
        auto& values = prim.painted.ensure(ch.map, prim.vertexCount());
        glm::vec3 value(0.0f);
        value[ch.component] = v;
        std::fill(values.begin(), values.end(), value);
    }
}

// Measures of one third (0 = left) of a render against the unpainted render.
struct Frame {
    Image styl, cov;
};

bool covered(const Frame& f, int x, int y) {
    return f.cov.at(x, y, 3) > 0.5f;
}

bool nearSilhouette(const Frame& f, int x, int y, int r) {
    bool c = covered(f, x, y);
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            int qx = std::clamp(x + dx, 0, kW - 1), qy = std::clamp(y + dy, 0, kH - 1);
            if (covered(f, qx, qy) != c) return true;
        }
    return false;
}

struct Measures {
    double lumaObj = 0, paperShare = 0, lumaRim = 0, gradient = 0, maxDiff = 0;
    int spread = 0;
    int changed = 0;        // pixels that change by > 3/255
    int maxX = 0, maxY = 0; // where the largest change is
};

// The columns [x0, x1) of each twin: the image is split halfway across the gaps between the three runs of
// covered columns (perspective widens the outer spheres, so equal thirds would cut into them).
std::array<int, 4> twinColumns(const Frame& base) {
    std::vector<std::pair<int, int>> runs;
    for (int x = 0; x < kW; ++x) {
        bool any = false;
        for (int y = 0; y < kH && !any; ++y) any = covered(base, x, y);
        if (any && (runs.empty() || runs.back().second != x - 1)) runs.push_back({x, x});
        if (any) runs.back().second = x;
    }
    EXPECT_EQ(runs.size(), 3u) << "the twins must be separated by gaps";
    if (runs.size() != 3) return {0, kW / 3, 2 * kW / 3, kW};
    return {0, (runs[0].second + runs[1].first) / 2, (runs[1].second + runs[2].first) / 2, kW};
}

Measures measure(const Frame& f, const Frame& base, int third, glm::vec3 paper) {
    Measures m;
    int nObj = 0, nRim = 0, nGrad = 0;
    const std::array<int, 4> cols = twinColumns(base);
    const int x0 = cols[static_cast<size_t>(third)], x1 = cols[static_cast<size_t>(third) + 1];
    for (int y = 1; y < kH - 1; ++y)
        for (int x = std::max(x0, 1); x < std::min(x1, kW - 1); ++x) {
            glm::vec4 c = pixel(f.styl, x, y);
            float l = lumaOf(c);
            double diff = glm::length(glm::vec3(c - pixel(base.styl, x, y)));
            m.changed += diff > 3.0 / 255.0;
            if (diff > m.maxDiff) {
                m.maxDiff = diff;
                m.maxX = x;
                m.maxY = y;
            }
            bool obj = covered(base, x, y);
            if (obj) {
                ++nObj;
                m.lumaObj += l;
                m.paperShare += glm::length(glm::vec3(c) - paper) < 0.05f;
                if (nearSilhouette(base, x, y, 3)) {
                    ++nRim;
                    m.lumaRim += l;
                }
            } else {
                m.spread += l < lumaOf(pixel(base.styl, x, y)) - 0.05f;
            }
            if (nearSilhouette(base, x, y, 2)) {
                ++nGrad;
                m.gradient += std::abs(lumaOf(pixel(f.styl, x + 1, y)) - lumaOf(pixel(f.styl, x - 1, y))) +
                              std::abs(lumaOf(pixel(f.styl, x, y + 1)) - lumaOf(pixel(f.styl, x, y - 1)));
            }
        }
    m.lumaObj /= std::max(nObj, 1);
    m.paperShare /= std::max(nObj, 1);
    m.lumaRim /= std::max(nRim, 1);
    m.gradient /= std::max(nGrad, 1);
    return m;
}

// What Expect::Changed asks for: an effect over a region of the twin, not one stray pixel. The fewest any
// Changed row gives on Mesa llvmpipe is 219 (oil abstraction.shape -1); +1 against -1, 285.
constexpr int kChangedPixels = 20;

// Whether `got` (against `base`) shows the expected effect; `why` says what was measured.
bool holds(Expect e, const Measures& got, const Measures& base, std::string& why) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "object luma %.3f -> %.3f, paper %.1f%% -> %.1f%%, rim luma %.3f -> %.3f, gradient %.4f -> "
                  "%.4f, %d paper pixels darkened, largest change %.4f, %d pixels changed",
                  base.lumaObj, got.lumaObj, 100 * base.paperShare, 100 * got.paperShare, base.lumaRim,
                  got.lumaRim, base.gradient, got.gradient, got.spread, got.maxDiff, got.changed);
    why = buf;
    switch (e) {
    case Expect::Darker:
        return got.lumaObj < base.lumaObj - 0.02;
    case Expect::Lighter:
        return got.lumaObj > base.lumaObj + 0.02;
    case Expect::MorePaper:
        return got.paperShare > base.paperShare + 0.03;
    case Expect::DarkerRim:
        return got.lumaRim < base.lumaRim - 0.02;
    case Expect::SofterEdges:
        return got.gradient < 0.9 * base.gradient;
    case Expect::SharperEdges:
        return got.gradient > 1.05 * base.gradient;
    case Expect::SpreadsOutside:
        return got.spread > 30;
    case Expect::Changed:
        return got.changed >= kChangedPixels;
    case Expect::Slight:
        return got.changed >= 1;
    case Expect::Unchanged:
        return got.maxDiff <= 2.0 / 255.0;
    }
    return false;
}

class CrossStyle : public GpuTest {};

} // namespace

TEST_F(CrossStyle, EveryDeclaredChannelHasItsStyleMeaningOnTwinsPaintedPlusAndMinusOne) {
    gpu::ShaderLibrary shaders(shaderRoot());
    render::Renderer renderer(shaders);
    auto render = [&](const Scene& scene) {
        renderer.invalidateScene();
        renderer.render(scene, frontView(scene), {kW, kH});
        EXPECT_TRUE(shaders.diagnostics().empty()) << shaders.diagnostics().front().log;
        return Frame{renderer.readTarget("stylization"), renderer.readTarget("colour")};
    };
    int checkedStyles = 0, checkedUsed = 0;
    for (const StyleDecl& style : styleDecls()) {
        if (style.effects.empty()) continue; // the framework alone has no style controls
        ++checkedStyles;
        // Rows for this style must name channels the style uses.
        for (const Row& r : kTable) {
            if (style.name != r.style) continue;
            auto ch = parseControlChannel(r.channel);
            ASSERT_TRUE(ch.has_value()) << "table row names an unknown channel " << r.channel;
            EXPECT_TRUE(effectUsed(style, *ch)) << "the table has a row for " << style.name << " "
                                                << r.channel << ", which the style declares unused";
        }
        Scene scene;
        auto n = twins(scene);
        scene.stylization.style = style.name;
        const glm::vec3 paper =
            paramColor(scene.stylization.params, *frameworkDecl().params.find("substrateColor"));
        Frame base = render(scene);
        Measures baseM[3];
        for (int t = 0; t < 3; ++t) baseM[t] = measure(base, base, t, paper);
        for (int i = 0; i < kControlChannelCount; ++i) {
            ControlChannel ch{static_cast<ControlMap>(i / 3), i % 3};
            const std::string name(controlChannelName(ch));
            bool used = effectUsed(style, ch);
            const Row* row = findRow(style.name, name);
            if (used && !row) {
                ADD_FAILURE()
                    << style.name << " declares " << name << " (" << effectLabel(style, ch)
                    << ") used, but the cross-style table has no expectation for it: add a row to kTable";
                continue;
            }
            Expect plus = used ? row->plus : Expect::Unchanged, minus = used ? row->minus : Expect::Unchanged;
            Scene painted = scene;
            paint(painted, n[0], ch, 1.0f);
            paint(painted, n[2], ch, -1.0f);
            Frame f = render(painted);
            if (const char* dir = std::getenv("EASEL_TEST_DUMP")) {
                writeImage(std::string(dir) + "/cross-" + style.name + "-" + name + ".png", f.styl);
                writeImage(std::string(dir) + "/cross-" + style.name + "-base.png", base.styl);
            }
            std::string why;
            Measures mp = measure(f, base, 0, paper), mu = measure(f, base, 1, paper),
                     mm = measure(f, base, 2, paper);
            bool okPlus = holds(plus, mp, baseM[0], why);
            std::printf("%-10s %-20s %-26s +1 %-15s %s\n", style.name.c_str(), name.c_str(),
                        effectLabel(style, ch).c_str(), expectName(plus), why.c_str());
            EXPECT_TRUE(okPlus) << style.name << " " << name << " +1: expected " << expectName(plus) << "; "
                                << why;
            bool okMinus = holds(minus, mm, baseM[2], why);
            std::printf("%-10s %-20s %-26s -1 %-15s %s\n", style.name.c_str(), name.c_str(),
                        effectLabel(style, ch).c_str(), expectName(minus), why.c_str());
            EXPECT_TRUE(okMinus) << style.name << " " << name << " -1: expected " << expectName(minus) << "; "
                                 << why;
            // Where either sign only has to change the image, +1 and -1 must not change it the same way: the
            // twins painted the other way round give another image of each twin.
            if (plus == Expect::Changed || minus == Expect::Changed || minus == Expect::Slight) {
                Scene flipped = scene;
                paint(flipped, n[0], ch, -1.0f);
                paint(flipped, n[2], ch, 1.0f);
                Frame g = render(flipped);
                const Measures left = measure(g, f, 0, paper), right = measure(g, f, 2, paper);
                std::printf("%-10s %-20s +1 against -1: %d and %d pixels differ, largest %.4f and %.4f\n",
                            style.name.c_str(), name.c_str(), left.changed, right.changed, left.maxDiff,
                            right.maxDiff);
                EXPECT_GE(left.changed, kChangedPixels)
                    << style.name << " " << name << ": +1 and -1 look alike";
                EXPECT_GE(right.changed, kChangedPixels)
                    << style.name << " " << name << ": +1 and -1 look alike";
            }
            // The unpainted twin in the middle stays as it was, except where a painted neighbour's effect
            // spreads over the paper between them (bleeding, smudging, mixing).
            if (plus != Expect::SpreadsOutside) {
                holds(Expect::Unchanged, mu, baseM[1], why);
                EXPECT_LE(mu.maxDiff, 2.0 / 255.0)
                    << style.name << " " << name << ": the unpainted twin changed, at (" << mu.maxX << ", "
                    << mu.maxY << ")";
            }
            checkedUsed += used;
        }
    }
    EXPECT_GE(checkedStyles, 3); // watercolor, oil and charcoal
    EXPECT_GE(checkedUsed, 15);
}
