// Live control channels (scene/live_controls.h): which channels something in the scene can make non-zero,
// and the style declarations that compile a pass's effects only for those (PassDecl::controls, skipUnless).
#include "scene/live_controls.h"
#include "scene/primitives.h"
#include "scene/scene.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

using namespace easel;

namespace {

Scene oneSphere() {
    Scene s;
    addObject(s, "Sphere", makeSphere(1.0f, 8, 4), glm::vec3(0.5f), glm::vec3(0.0f));
    return s;
}

Primitive& firstPrimitive(Scene& s) {
    return s.meshes.front().primitives.front();
}

ControlSet only(std::initializer_list<ControlChannel> channels) {
    ControlSet set;
    for (ControlChannel c : channels) set.set(static_cast<size_t>(c.index()));
    return set;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

TEST(LiveControls, AnUnpaintedSceneDrivesNoChannel) {
    Scene s = oneSphere();
    EXPECT_TRUE(liveControls(s).none());
    EXPECT_TRUE(controlNames(liveControls(s)).empty());
}

TEST(LiveControls, APaintedMapMakesLiveOnlyItsNonZeroFiniteComponents) {
    Scene s = oneSphere();
    Primitive& prim = firstPrimitive(s);
    auto& edge = prim.painted.ensure(ControlMap::Edge, prim.vertexCount());
    // An allocated map of zeros (painted, then erased) drives nothing.
    EXPECT_TRUE(liveControls(s).none());
    edge[3] = glm::vec3(0.0f, -0.5f, 0.0f);
    edge[4] =
        glm::vec3(std::numeric_limits<float>::quiet_NaN(), 0.0f, std::numeric_limits<float>::infinity());
    EXPECT_EQ(liveControls(s), only({{ControlMap::Edge, 1}}));
    EXPECT_EQ(controlNames(liveControls(s)), std::vector<std::string>{"edge.width"});
    edge[5] = glm::vec3(1e-30f, 0.0f, 0.0f);
    EXPECT_EQ(liveControls(s), only({{ControlMap::Edge, 0}, {ControlMap::Edge, 1}}));
}

TEST(LiveControls, KeysCountAtEveryTimeNotOnlyNow) {
    Scene s = oneSphere();
    PaintKey key;
    key.time = 2.0;
    key.vertices = {7};
    key.values = {glm::vec3(0.0f, 0.0f, 0.25f)};
    firstPrimitive(s).keys.maps[static_cast<size_t>(ControlMap::Pigment)].push_back(key);
    EXPECT_EQ(liveControls(s), only({{ControlMap::Pigment, 2}}));
}

TEST(LiveControls, MaterialNoiseAndSceneControlsDriveTheirChannels) {
    Scene s = oneSphere();
    s.materials.front().noise[static_cast<size_t>(ControlChannel{ControlMap::Substrate, 0}.index())].enabled =
        true;
    s.stylization.controls.offset[11] = 0.2f;
    s.stylization.controls.offset[10] = std::numeric_limits<float>::quiet_NaN(); // written as 0
    s.stylization.controls.noise[0].enabled = true;
    EXPECT_EQ(liveControls(s),
              only({{ControlMap::Substrate, 0}, {ControlMap::Abstraction, 2}, {ControlMap::Pigment, 0}}));
}

TEST(LiveControls, DefineStemsFollowTheChannelNames) {
    EXPECT_EQ(controlDefineStem({ControlMap::Pigment, 2}), "PIGMENT_DENSITY");
    EXPECT_EQ(controlDefineStem({ControlMap::Substrate, 1}), "SUBSTRATE_U_INCLINATION");
    EXPECT_EQ(controlDefineStem({ControlMap::Abstraction, 2}), "ABSTRACTION_BLENDING");
}

// A shader that tests LIVE_<stem> for a channel its pass does not declare would never see the define and
// silently lose the effect; a declared channel the shader never tests only multiplies variants. Both fail.
TEST(LiveControls, EveryPassDeclaresExactlyTheChannelsItsShaderTests) {
    const std::regex live("LIVE_([A-Z_]+)");
    for (const StyleDecl& style : styleDecls())
        for (const PassDecl& pass : framePasses(style)) {
            if (pass.kind != PassKind::Fullscreen) continue;
            const std::string src = readFile(std::string(EASEL_SOURCE_DIR) + "/shaders/" + pass.shader);
            ASSERT_FALSE(src.empty()) << pass.shader;
            std::set<std::string> tested, declared;
            for (auto it = std::sregex_iterator(src.begin(), src.end(), live); it != std::sregex_iterator();
                 ++it)
                tested.insert((*it)[1].str());
            for (ControlChannel c : pass.controls) declared.insert(controlDefineStem(c));
            EXPECT_EQ(tested, declared) << style.name << "/" << pass.name << " (" << pass.shader << ")";
        }
}

TEST(LiveControls, APassSkippedWithoutControlsMustWorkInPlace) {
    StyleDecl s;
    s.name = "test";
    PassDecl p;
    p.name = "copyOut";
    p.shader = "common/copy.frag";
    p.inputs = {"stylization"};
    p.outputs = {"bleeding"};
    p.skipUnless = {{ControlMap::Abstraction, 2}};
    s.passes = {p};
    EXPECT_THROW(framePasses(s), std::invalid_argument);
    s.passes[0].outputs = {"stylization"};
    EXPECT_NO_THROW(framePasses(s));
}
