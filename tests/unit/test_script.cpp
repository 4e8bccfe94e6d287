#include "edit/script.h"
#include "grid_mesh.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

using namespace easel;
using namespace easel::testing;

namespace {
struct RecordingHost : ScriptHost {
    std::vector<std::string> ops;
    int rendered = 0;
    EditError appCommand(const std::string& op, const nlohmann::json& cmd) override {
        ops.push_back(op);
        if (op == "save" && !cmd.contains("path")) return std::string("missing field 'path'");
        if (op == "open" || op == "save" || op == "screenshot" || op == "quit") return std::nullopt;
        return "unknown op '" + op + "'";
    }
    void afterCommand() override { ++rendered; }
};

struct ScriptFixture {
    Scene scene;
    Editor editor{scene};
    RecordingHost host;
    ScriptRunner runner{editor, &host};
    ScriptFixture() {
        addNode(scene, makeGridPrimitive(41, 0.05f), "plane");
        addNode(scene, makeGridPrimitive(5, 0.05f), "other", {5, 0, 0});
    }
    const Primitive& plane() const { return scene.meshes[0].primitives[0]; }
};
} // namespace

TEST(Script, PaintsThroughTheCommandLayerAndUndoes) {
    ScriptFixture f;
    auto r = f.runner.runText(R"(# paint the plane
{"op":"select","name":"plane"}
{"op":"camera","eye":[0,0,3],"target":[0,0,0],"fov":45,"width":400,"height":400}
{"op":"brush","channel":"pigment.density","mode":"add","radius_px":30,"strength":0.5,"falloff":"linear"}
{"op":"stroke","points":[[0.4,0.5],[0.6,0.5]]}
)");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.commands, 4);
    EXPECT_EQ(f.host.rendered, 4);
    ASSERT_TRUE(f.plane().painted.painted(ControlMap::Pigment));
    // The centre vertex (20, 20) lies under the stroke.
    EXPECT_GT(f.plane().painted.value(ControlMap::Pigment, 20 * 41 + 20).z, 0.0f);
    EXPECT_EQ(f.plane().painted.value(ControlMap::Pigment, 0).z, 0.0f); // a corner is out of reach
    EXPECT_FALSE(f.scene.meshes[1].primitives[0].painted.anyPainted());
    EXPECT_EQ(f.editor.history().undoCount(), 1u);
    r = f.runner.runText(R"({"op":"undo"})");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(f.plane().painted.anyPainted());
    r = f.runner.runText(R"({"op":"redo"})");
    EXPECT_TRUE(f.plane().painted.anyPainted());
}

TEST(Script, FloodFrameKeyAndParams) {
    ScriptFixture f;
    auto r = f.runner.runText(R"({"op":"select","name":"plane"}
{"op":"frame","frame":0}
{"op":"flood","channel":"edge.intensity","value":1}
{"op":"key","what":"paint"}
{"op":"frame","frame":24}
{"op":"reset","channel":"edge.intensity"}
{"op":"key","what":"paint","interpolation":"linear"}
{"op":"frame","frame":12}
)");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FLOAT_EQ(f.plane().painted.value(ControlMap::Edge, 100).x, 0.25f);
    EXPECT_EQ(f.plane().keys.maps[static_cast<size_t>(ControlMap::Edge)].size(), 2u);
    r = f.runner.runText(R"({"op":"param","name":"noSuch","value":1})");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("noSuch"), std::string::npos);
}

TEST(Script, AppOpsGoToTheHostAndQuitStops) {
    ScriptFixture f;
    auto r = f.runner.runText(R"({"op":"open","path":"a.gltf"}
{"op":"screenshot","path":"x.png"}
{"op":"quit"}
{"op":"select","name":"nope"}
)");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.quit);
    EXPECT_EQ(f.host.ops, (std::vector<std::string>{"open", "screenshot", "quit"}));
    // Without a host, app ops fail with a clear message.
    Scene s;
    Editor e(s);
    ScriptRunner bare(e);
    auto r2 = bare.runText("{\"op\":\"save\",\"path\":\"p\"}\n");
    EXPECT_FALSE(r2.ok);
    EXPECT_EQ(r2.errorLine, 1);
}

// A stroke may start or end beyond the edges of the view (-1..2): it paints where it crosses the surface.
TEST(Script, AStrokeMayCrossTheEdgesOfTheView) {
    ScriptFixture f;
    auto r = f.runner.runText(R"({"op":"select","name":"plane"}
{"op":"camera","eye":[0,0,3],"target":[0,0,0],"fov":45,"width":400,"height":400}
{"op":"brush","channel":"pigment.density","mode":"add","radius_px":30,"strength":0.5,"falloff":"linear"}
{"op":"stroke","points":[[-1,0.5],[2,0.5]]}
)");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GT(f.plane().painted.value(ControlMap::Pigment, 20 * 41 + 20).z, 0.0f);
}

TEST(Script, EachFailureNamesItsLine) {
    const std::pair<const char*, const char*> bad[] = {
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\nnot json\n", "not valid JSON"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n{\"op\":\"brush\",\"mode\":\"glow\"}\n", "unknown mode"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n{\"op\":\"brush\",\"channel\":\"pigment.x\"}\n",
         "unknown channel"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n{\"op\":\"stroke\",\"points\":[[0.5]]}\n", "each point"},
        // Found by the script harness: a point a million views away made 100,000 dabs of ray casts.
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n"
         "{\"op\":\"stroke\",\"points\":[[0.4,0.5],[610828.5,-0.48]]}\n",
         "point 2 (610828, -0.48) is outside -1..2"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n{\"op\":\"flood\",\"value\":\"a\"}\n",
         "must be a number"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n{\"op\":\"undo\"}\n", "nothing to undo"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n{\"op\":\"dance\"}\n", "unknown op"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n[1,2]\n", "JSON object"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n{\"op\":\"save\"}\n", "path"},
        {"{\"op\":\"select\",\"name\":\"plane\"}\n\n{\"op\":\"brush\",\"strength\":1e999}\n",
         "not valid JSON"},
    };
    for (const auto& [text, what] : bad) {
        ScriptFixture f;
        auto r = f.runner.runText(text);
        EXPECT_FALSE(r.ok) << text;
        EXPECT_EQ(r.errorLine, 3) << text;
        EXPECT_NE(r.error.find("line 3"), std::string::npos) << r.error;
        EXPECT_NE(r.error.find(what), std::string::npos) << r.error;
    }
}

TEST(Script, BrushExtremesAreClampedNotRejected) {
    ScriptFixture f;
    auto r = f.runner.runText(R"({"op":"select","name":"plane"}
{"op":"brush","radius":0,"strength":1000,"value":-1e30,"mirror":"xz","front_faces":false}
{"op":"stroke","points":[[0.5,0.5]]}
)");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(f.editor.brush.strength, kMaxStrength);
    EXPECT_EQ(f.editor.brush.value, -kPaintValueLimit);
    EXPECT_TRUE(f.editor.brush.mirror[0] && !f.editor.brush.mirror[1] && f.editor.brush.mirror[2]);
    EXPECT_FALSE(f.plane().painted.anyPainted()); // radius 0 paints nothing
    EXPECT_EQ(r.warnings.size(), 1u);
}
