// Pass graph: order, ping-pong of read-write targets, only needed targets allocated, disabled passes.
#include "gpu_fixture.h"
#include "render/pass_graph.h"
#include "render_helpers.h"
#include "scene/primitives.h"

#include <algorithm>
#include <set>
#include <stdexcept>

using namespace easel;
using namespace easel::render;

namespace {

TargetDecl target(const std::string& name, TargetFormat f = TargetFormat::RGBA16F) {
    return {name, f, TargetSize::Scaled, ""};
}

// A pass that clears its first output to a value and records that it ran.
GraphPass fill(const std::string& name, std::vector<std::string> in, std::vector<std::string> out,
               float value, std::vector<std::string>& log) {
    GraphPass p;
    p.decl.name = name;
    p.decl.label = name;
    p.decl.inputs = std::move(in);
    p.decl.outputs = std::move(out);
    p.execute = [name, value, &log](PassContext&) {
        log.push_back(name);
        const float v[4] = {value, value, value, value};
        glClearBufferfv(GL_COLOR, 0, v);
    };
    return p;
}

// A pass whose output depends on its input's contents: it reads the first texel of its first input and
// clears its output to that value + `add` (so a clobbered input shows in every later target). It records the
// texture names it sampled and wrote.
struct Uses {
    std::map<std::string, std::set<GLuint>> sampled, written;
};
GraphPass addTo(const std::string& name, std::vector<std::string> in, std::vector<std::string> out, float add,
                Uses& uses) {
    GraphPass p;
    p.decl.name = p.decl.label = name;
    p.decl.inputs = std::move(in);
    p.decl.outputs = std::move(out);
    p.execute = [name, add, &uses](PassContext& ctx) {
        float sum = add;
        for (const auto& [input, tex] : ctx.inputs) {
            uses.sampled[name].insert(tex->id());
            sum += tex->readRGBA()[0];
        }
        for (int i = 0; i < 8; ++i) {
            GLint id = 0;
            glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER,
                                                  static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i),
                                                  GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &id);
            if (id != 0) uses.written[name].insert(static_cast<GLuint>(id));
            const float v[4] = {sum, sum, sum, sum};
            if (id != 0) glClearBufferfv(GL_COLOR, i, v);
        }
    };
    return p;
}

// a -> b -> c -> d, each living two passes; "long" is written first and read last.
std::vector<GraphPass> chain(Uses& uses) {
    std::vector<GraphPass> passes;
    passes.push_back(addTo("p0", {}, {"a", "long"}, 1.0f, uses));
    passes.push_back(addTo("p1", {"a"}, {"b"}, 2.0f, uses));
    passes.push_back(addTo("p2", {"b"}, {"c"}, 4.0f, uses));
    passes.push_back(addTo("p3", {"c"}, {"d"}, 8.0f, uses));
    passes.push_back(addTo("p4", {"d", "long"}, {"out"}, 0.5f, uses));
    return passes;
}
std::vector<TargetDecl> chainTargets() {
    return {target("a"), target("b"), target("c"), target("d"), target("long"), target("out")};
}

const TargetInfo& infoOf(const PassGraph& g, const std::string& name) {
    for (const auto& t : g.targets())
        if (t.name == name) return t;
    throw std::runtime_error("no target " + name);
}

} // namespace

class PassGraphTest : public easel::testing::GpuTest {};

TEST_F(PassGraphTest, AllocatesOnlyTargetsThatPassesUse) {
    std::vector<std::string> log;
    PassGraph g;
    std::vector<TargetDecl> decls = {target("a"), target("b"), target("unused1"), target("unused2")};
    std::vector<GraphPass> passes;
    passes.push_back(fill("first", {}, {"a"}, 1.0f, log));
    passes.push_back(fill("second", {"a"}, {"b"}, 2.0f, log));
    g.build(std::move(passes), decls, {8, 4}, {8, 4});
    ASSERT_EQ(g.targets().size(), 2u);
    EXPECT_EQ(g.target("unused1"), nullptr);
    EXPECT_EQ(g.targetBytes(), 2u * 8 * 4 * 8);
    g.execute();
    EXPECT_EQ(log, (std::vector<std::string>{"first", "second"}));
    EXPECT_FLOAT_EQ(g.target("b")->readRGBA()[0], 2.0f);
}

TEST_F(PassGraphTest, SizesFollowTheRenderScaleTheViewportOrAreFixed) {
    std::vector<std::string> log;
    PassGraph g;
    TargetDecl fixed{"lut", TargetFormat::RGBA8, TargetSize::Fixed, "", 16, 2};
    TargetDecl out{"out", TargetFormat::RGBA8, TargetSize::Output, ""};
    std::vector<GraphPass> passes;
    passes.push_back(fill("a", {}, {"scaled"}, 1.0f, log));
    passes.push_back(fill("b", {}, {"lut"}, 1.0f, log));
    passes.push_back(fill("c", {"scaled", "lut"}, {"out"}, 1.0f, log));
    g.build(std::move(passes), {target("scaled"), fixed, out}, {50, 30}, {100, 60});
    EXPECT_EQ(g.target("scaled")->width(), 50);
    EXPECT_EQ(g.target("out")->width(), 100);
    EXPECT_EQ(g.target("lut")->width(), 16);
    g.resize({25, 15}, {100, 60});
    EXPECT_EQ(g.target("scaled")->height(), 15);
    EXPECT_EQ(g.target("lut")->height(), 2);
}

TEST_F(PassGraphTest, ReadBeforeWriteAndUndeclaredTargetsAreErrors) {
    std::vector<std::string> log;
    PassGraph g;
    std::vector<GraphPass> passes;
    passes.push_back(fill("reader", {"a"}, {"b"}, 1.0f, log));
    EXPECT_THROW(g.build(std::move(passes), {target("a"), target("b")}, {4, 4}, {4, 4}), std::runtime_error);
    std::vector<GraphPass> p2;
    p2.push_back(fill("writer", {}, {"nope"}, 1.0f, log));
    EXPECT_THROW(g.build(std::move(p2), {target("a")}, {4, 4}, {4, 4}), std::runtime_error);
}

TEST_F(PassGraphTest, ReadWriteTargetIsPingPonged) {
    // "accumulate" reads and writes "x": it must read the previous contents from one texture and write the
    // other, never the one it samples.
    std::vector<std::string> log;
    PassGraph g;
    std::vector<GraphPass> passes;
    passes.push_back(fill("init", {}, {"x"}, 1.0f, log));
    GraphPass acc;
    acc.decl.name = acc.decl.label = "accumulate";
    acc.decl.inputs = {"x"};
    acc.decl.outputs = {"x"};
    GLuint sampled = 0, written = 0;
    acc.execute = [&](PassContext& ctx) {
        sampled = ctx.inputs.at("x")->id();
        GLint id = 0;
        glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                              GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &id);
        written = static_cast<GLuint>(id);
        const float v[4] = {5, 5, 5, 5};
        glClearBufferfv(GL_COLOR, 0, v);
    };
    passes.push_back(std::move(acc));
    g.build(std::move(passes), {target("x")}, {4, 4}, {4, 4});
    ASSERT_EQ(g.targets().size(), 1u);
    EXPECT_EQ(g.targets()[0].copies, 2);
    g.execute();
    EXPECT_NE(sampled, 0u);
    EXPECT_NE(sampled, written);
    EXPECT_EQ(g.target("x")->id(), written); // the latest contents are what the debug view shows
    EXPECT_FLOAT_EQ(g.target("x")->readRGBA()[0], 5.0f);
}

TEST_F(PassGraphTest, DisabledPassIsSkippedOrPassesItsInputThrough) {
    std::vector<std::string> log;
    PassGraph g;
    bool copied = false;
    g.setCopyFunction([&](const gpu::Texture2D&, Extent) {
        copied = true;
        const float v[4] = {7, 7, 7, 7};
        glClearBufferfv(GL_COLOR, 0, v);
    });
    std::vector<GraphPass> passes;
    passes.push_back(fill("source", {}, {"a"}, 1.0f, log));
    passes.push_back(fill("inPlace", {"a"}, {"a"}, 3.0f, log));
    passes.push_back(fill("resample", {"a"}, {"b"}, 4.0f, log));
    g.build(std::move(passes), {target("a"), target("b")}, {4, 4}, {4, 4});
    ASSERT_TRUE(g.setEnabled("inPlace", false));
    ASSERT_TRUE(g.setEnabled("resample", false));
    EXPECT_FALSE(g.setEnabled("nosuchpass", false));
    g.execute();
    EXPECT_EQ(log, (std::vector<std::string>{"source"}));
    EXPECT_FLOAT_EQ(g.target("a")->readRGBA()[0], 1.0f); // in-place pass skipped: contents unchanged
    EXPECT_TRUE(copied);                                 // b still gets a's contents
    EXPECT_FLOAT_EQ(g.target("b")->readRGBA()[0], 7.0f);
    EXPECT_FALSE(g.timings()[1].enabled);
}

// A switched-off pass with several outputs (like the framework's adjustLoad: stylization, linearDepth,
// substrate) passes its first input to its first output and leaves the others alone: a ping-pong output it
// also reads keeps the copy the earlier pass wrote, frame after frame, and nothing else is drawn into.
TEST_F(PassGraphTest, ADisabledPassWithSeveralOutputsWritesOnlyItsFirst) {
    PassGraph g;
    g.setCopyFunction([](const gpu::Texture2D&, Extent) {
        const float v[4] = {7, 7, 7, 7};
        glClearBufferfv(GL_COLOR, 0, v);
    });
    GraphPass source;
    source.decl.name = source.decl.label = "source";
    source.decl.outputs = {"s", "d"};
    source.execute = [](PassContext&) {
        const float one[4] = {1, 1, 1, 1}, two[4] = {2, 2, 2, 2};
        glClearBufferfv(GL_COLOR, 0, one);
        glClearBufferfv(GL_COLOR, 1, two);
    };
    std::vector<std::string> log;
    std::vector<GraphPass> passes;
    passes.push_back(std::move(source));
    passes.push_back(fill("adjust", {"s", "d"}, {"t", "d", "sub"}, 5.0f, log));
    passes.push_back(fill("after", {"t", "d", "sub"}, {"out"}, 6.0f, log));
    g.build(std::move(passes), {target("s"), target("d"), target("t"), target("sub"), target("out")}, {4, 4},
            {4, 4});
    ASSERT_TRUE(g.setEnabled("adjust", false));
    for (int frame = 0; frame < 3; ++frame) {
        g.execute();
        EXPECT_FLOAT_EQ(g.target("t")->readRGBA()[0], 7.0f) << "frame " << frame; // passed through
        EXPECT_FLOAT_EQ(g.target("d")->readRGBA()[0], 2.0f) << "frame " << frame; // source's copy
    }
    EXPECT_EQ(log, (std::vector<std::string>{"after", "after", "after"}));
}

// The renderer skips a pass whose effects no live control drives: like a disabled pass, whatever the
// user's switch, which it leaves alone; unskipped, the pass runs again.
TEST_F(PassGraphTest, ASkippedPassRunsNoMoreUntilUnskippedAndKeepsItsEnabledState) {
    std::vector<std::string> log;
    PassGraph g;
    std::vector<GraphPass> passes;
    passes.push_back(fill("source", {}, {"a"}, 1.0f, log));
    passes.push_back(fill("inPlace", {"a"}, {"a"}, 3.0f, log));
    g.build(std::move(passes), {target("a")}, {4, 4}, {4, 4});
    ASSERT_TRUE(g.setSkipped("inPlace", true));
    EXPECT_FALSE(g.setSkipped("nosuchpass", true));
    g.execute();
    EXPECT_EQ(log, (std::vector<std::string>{"source"}));
    EXPECT_FLOAT_EQ(g.target("a")->readRGBA()[0], 1.0f);
    EXPECT_TRUE(g.isEnabled("inPlace"));
    EXPECT_TRUE(g.isSkipped("inPlace"));
    EXPECT_TRUE(g.timings()[1].enabled);
    EXPECT_TRUE(g.timings()[1].skipped);
    EXPECT_EQ(g.timings()[1].gpuMs, 0.0);
    ASSERT_TRUE(g.setSkipped("inPlace", false));
    log.clear();
    g.execute();
    EXPECT_EQ(log, (std::vector<std::string>{"source", "inPlace"}));
    EXPECT_FLOAT_EQ(g.target("a")->readRGBA()[0], 3.0f);
}

TEST_F(PassGraphTest, EveryPassIsTimed) {
    std::vector<std::string> log;
    PassGraph g;
    std::vector<GraphPass> passes;
    passes.push_back(fill("p1", {}, {"a"}, 1.0f, log));
    passes.push_back(fill("p2", {"a"}, {"b"}, 1.0f, log));
    g.build(std::move(passes), {target("a"), target("b")}, {64, 64}, {64, 64});
    for (int i = 0; i < 4; ++i) g.execute();
    ASSERT_EQ(g.timings().size(), 2u);
    for (const auto& t : g.timings()) {
        // Binding the outputs and clearing them takes some time on any clock: a stuck timer reads 0.
        EXPECT_GT(t.cpuMs, 0.0) << t.name;
        EXPECT_GE(t.gpuMs, 0.0) << t.name;
        EXPECT_FALSE(t.gpuHistory.empty()) << t.name; // GPU timer results arrive a frame or two later
        EXPECT_TRUE(std::any_of(t.gpuHistory.begin(), t.gpuHistory.end(), [](float ms) { return ms > 0.0f; }))
            << t.name << ": every GPU measurement is 0";
        // A 64x64 clear takes well under a second: no sample is the time since boot (llvmpipe's first query).
        for (float ms : t.gpuHistory) EXPECT_LT(ms, 1000.0f) << t.name;
    }
}

TEST_F(PassGraphTest, AReadWriteTargetHoldsThePreviousFrameForItsFirstReader) {
    // "advect" reads and writes "history" and is its only writer: what it samples is what it wrote the frame
    // before (a previous-frame input: oil's advected noise coordinates), zeros on the first frame.
    std::vector<float> seen;
    int frame = 0;
    GraphPass advect;
    advect.decl.name = advect.decl.label = "advect";
    advect.decl.inputs = {"history"};
    advect.decl.outputs = {"history"};
    advect.execute = [&](PassContext& ctx) {
        seen.push_back(ctx.inputs.at("history")->readRGBA()[0]);
        const float v[4] = {static_cast<float>(++frame), 0, 0, 0};
        glClearBufferfv(GL_COLOR, 0, v);
    };
    PassGraph g;
    std::vector<GraphPass> passes;
    passes.push_back(std::move(advect));
    g.build(std::move(passes), {target("history", TargetFormat::RGBA32F)}, {4, 4}, {4, 4});
    for (int i = 0; i < 3; ++i) g.execute();
    EXPECT_EQ(seen, (std::vector<float>{0.0f, 1.0f, 2.0f}));
}

TEST_F(PassGraphTest, FloatTargetsKeep32BitPrecision) {
    // 1 + 2^-20 survives a 32-bit float target; a half float (11-bit mantissa) rounds it to 1.
    const float v = 1.0f + 1.0f / 1048576.0f;
    for (TargetFormat f : {TargetFormat::RGBA32F, TargetFormat::RGBA16F}) {
        std::vector<std::string> log;
        PassGraph g;
        std::vector<GraphPass> passes;
        passes.push_back(fill("write", {}, {"x"}, v, log));
        g.build(std::move(passes), {target("x", f)}, {2, 2}, {2, 2});
        g.execute();
        float got = g.target("x")->readRGBA()[0];
        if (f == TargetFormat::RGBA32F) {
            EXPECT_EQ(got, v);
        } else {
            EXPECT_EQ(got, 1.0f);
        }
    }
}

TEST_F(PassGraphTest, TargetsWithDisjointLifetimesShareATextureAndTheImageIsUnchanged) {
    Uses shared, own;
    PassGraph g, reference;
    reference.setSharing(false);
    g.setKept({"out"});
    reference.setKept({"out"});
    g.build(chain(shared), chainTargets(), {8, 8}, {8, 8});
    reference.build(chain(own), chainTargets(), {8, 8}, {8, 8});
    // a [0,1] and c [2,3] share, b [1,2] and d [3,4] share; long and out have their own.
    EXPECT_EQ(reference.textureCount(), 6u);
    EXPECT_EQ(g.textureCount(), 4u);
    EXPECT_EQ(g.targetBytes(), 4u * 8 * 8 * 8);
    EXPECT_EQ(reference.targetBytes(), 6u * 8 * 8 * 8);
    EXPECT_EQ(infoOf(g, "a").sharesWith, std::vector<std::string>{"c"});
    EXPECT_EQ(infoOf(g, "b").sharesWith, std::vector<std::string>{"d"});
    EXPECT_TRUE(infoOf(g, "long").sharesWith.empty());
    for (int frame = 0; frame < 2; ++frame) {
        g.execute();
        reference.execute();
        ASSERT_NE(g.target("out"), nullptr);
        EXPECT_EQ(g.target("out")->readRGBA(), reference.target("out")->readRGBA()); // bit for bit
        EXPECT_FLOAT_EQ(g.target("out")->readRGBA()[0], 1.0f + 2.0f + 4.0f + 8.0f + 1.0f + 0.5f);
    }
    EXPECT_EQ(*shared.written["p0"].begin(), *shared.written["p2"].begin()); // a and c: one texture
    EXPECT_EQ(*shared.written["p1"].begin(), *shared.written["p3"].begin()); // b and d: one texture
    // After the frame the targets whose texture was reused are not held (never another's data).
    EXPECT_EQ(g.target("a"), nullptr);
    EXPECT_EQ(g.overwrittenBy("a"), "c");
    EXPECT_EQ(g.target("b"), nullptr);
    ASSERT_NE(g.target("c"), nullptr);
    EXPECT_FLOAT_EQ(g.target("c")->readRGBA()[0], 7.0f);
    EXPECT_EQ(g.overwrittenBy("c"), "");
}

TEST_F(PassGraphTest, TargetsWithOverlappingLifetimesNeverShare) {
    Uses uses;
    PassGraph g;
    g.setKept({"out"});
    g.build(chain(uses), chainTargets(), {8, 8}, {8, 8});
    g.execute();
    // No pass writes a texture it samples, and "long" (alive from p0 to p4) shares with nothing.
    for (const auto& [pass, written] : uses.written)
        for (GLuint w : written) EXPECT_FALSE(uses.sampled[pass].count(w)) << pass;
    std::set<GLuint> others;
    for (const auto& [pass, written] : uses.written)
        if (pass != "p0") others.insert(written.begin(), written.end());
    const GLuint longTex = g.target("long")->id();
    EXPECT_FALSE(others.count(longTex));
    // Every pair of targets alive in one pass uses two textures: a pass's outputs, and each output against
    // every target still to be read later.
    for (const auto& t : g.targets())
        for (const auto& other : t.sharesWith) {
            const auto& o = infoOf(g, other);
            EXPECT_TRUE(std::find(o.sharesWith.begin(), o.sharesWith.end(), t.name) != o.sharesWith.end());
            // chain lifetimes: a [0,1] b [1,2] c [2,3] d [3,4]; only two apart may share
            auto index = [](const std::string& n) { return n[0] - 'a'; };
            EXPECT_GE(std::abs(index(t.name) - index(other)), 2) << t.name << " / " << other;
        }
}

TEST_F(PassGraphTest, KeptAndPreviousFrameTargetsAreNeverShared) {
    Uses uses;
    PassGraph g;
    g.setKept({"out", "a"});
    g.build(chain(uses), chainTargets(), {8, 8}, {8, 8});
    g.execute();
    EXPECT_TRUE(infoOf(g, "a").sharesWith.empty());
    ASSERT_NE(g.target("a"), nullptr); // kept: its contents after the frame are its own
    EXPECT_FLOAT_EQ(g.target("a")->readRGBA()[0], 1.0f);
    EXPECT_EQ(g.textureCount(), 5u); // b and d still share
    // Keeping another target replans at the next frame.
    g.setKept({"out", "a", "b"});
    g.execute();
    EXPECT_EQ(g.textureCount(), 6u);
    EXPECT_FLOAT_EQ(g.target("b")->readRGBA()[0], 3.0f);

    // "history" is read by its first writer (the previous frame's contents): it must keep its texture even
    // though its lifetime in the frame ends before "late" starts.
    Uses u2;
    PassGraph h;
    std::vector<GraphPass> passes;
    passes.push_back(addTo("advect", {"history"}, {"history"}, 1.0f, u2));
    passes.push_back(addTo("use", {"history"}, {"mid"}, 0.0f, u2));
    passes.push_back(addTo("late", {"mid"}, {"late"}, 0.0f, u2));
    h.build(std::move(passes), {target("history"), target("mid"), target("late")}, {4, 4}, {4, 4});
    for (int i = 0; i < 3; ++i) h.execute();
    EXPECT_TRUE(infoOf(h, "history").sharesWith.empty());
    EXPECT_FLOAT_EQ(h.target("history")->readRGBA()[0], 3.0f); // 1 per frame, accumulated
}

TEST_F(PassGraphTest, ASkippedFirstWriterKeepsItsTargetUnshared) {
    // With p2 switched off (it cannot pass through: no copy function), c is never written: it must not take
    // a's texture and show a's data as its own.
    Uses uses;
    PassGraph g;
    g.setKept({"out"});
    g.build(chain(uses), chainTargets(), {8, 8}, {8, 8});
    ASSERT_TRUE(infoOf(g, "c").sharesWith == std::vector<std::string>{"a"});
    g.setEnabled("p2", false);
    g.execute();
    EXPECT_TRUE(infoOf(g, "c").sharesWith.empty());
    ASSERT_NE(g.target("c"), nullptr);
    EXPECT_FLOAT_EQ(g.target("c")->readRGBA()[0], 0.0f); // never written: zeros, not a's 1
}

TEST_F(PassGraphTest, EveryStyleFrameIsBitIdenticalWithSharedTargetsAndNeedsLessMemory) {
    gpu::ShaderLibrary shaders(easel::testing::shaderRoot());
    Scene scene = makeDemoScene();
    const int w = 96, h = 54;
    const ViewCamera cam = easel::testing::framedView(scene, w, h);
    for (const StyleDecl& style : styleDecls()) {
        scene.stylization.style = style.name;
        render::Renderer shared(shaders), own(shaders);
        own.setTargetSharing(false);
        for (int frame = 0; frame < 2; ++frame) {
            shared.render(scene, cam, {w, h});
            own.render(scene, cam, {w, h});
        }
        ASSERT_TRUE(shaders.diagnostics().empty()) << shaders.diagnostics().front().log;
        EXPECT_EQ(shared.readTarget("output").pixels, own.readTarget("output").pixels) << style.name;
        EXPECT_LT(shared.graph().targetBytes(), own.graph().targetBytes()) << style.name;
        EXPECT_LT(shared.graph().textureCount(), own.graph().textureCount()) << style.name;
        // A target whose texture was reused is refused by name, not read with another target's data; kept,
        // it reads as without sharing.
        for (const auto& t : shared.graph().targets()) {
            if (shared.holds(t.name)) continue;
            try {
                (void)shared.readTarget(t.name);
                ADD_FAILURE() << style.name << " " << t.name << " read although its texture was reused";
            } catch (const std::runtime_error& e) {
                EXPECT_NE(std::string(e.what()).find("'" + t.name + "' was not kept"), std::string::npos)
                    << e.what();
            }
            shared.keepTargets({t.name});
            shared.render(scene, cam, {w, h});
            own.render(scene, cam, {w, h});
            ASSERT_TRUE(shared.holds(t.name));
            EXPECT_EQ(shared.readTarget(t.name).pixels, own.readTarget(t.name).pixels)
                << style.name << t.name;
            shared.keepTargets({});
            shared.render(scene, cam, {w, h});
            own.render(scene, cam, {w, h});
        }
    }
}

TEST(FramePasses, AStylePassThatReplacesAFrameworkPassRunsInItsPlace) {
    StyleDecl s;
    s.name = "test";
    PassDecl a;
    a.name = "styleA";
    PassDecl lit;
    lit.name = "myLighting";
    lit.replaces = "substrateLighting";
    PassDecl b;
    b.name = "styleB";
    s.passes = {a, lit, b};
    std::vector<std::string> names;
    for (const auto& p : framePasses(s)) names.push_back(p.name);
    std::vector<std::string> expected;
    for (const auto& p : frameworkDecl().before) expected.push_back(p.name);
    expected.push_back("styleA");
    expected.push_back("styleB");
    for (const auto& p : frameworkDecl().after)
        expected.push_back(p.name == "substrateLighting" ? "myLighting" : p.name);
    EXPECT_EQ(names, expected);
    // The oil style: impasto lighting instead of substrate lighting, last.
    const StyleDecl* oil = findStyle("oil");
    ASSERT_NE(oil, nullptr);
    auto oilPasses = framePasses(*oil);
    EXPECT_EQ(oilPasses.back().name, "impastoLighting");
    for (const auto& p : oilPasses) EXPECT_NE(p.name, "substrateLighting");

    s.passes[1].replaces = "noSuchPass";
    EXPECT_THROW(framePasses(s), std::invalid_argument);
    s.passes[1].replaces = "substrateLighting";
    s.passes[2].replaces = "substrateLighting";
    EXPECT_THROW(framePasses(s), std::invalid_argument);
}
