// Skinned and morphed meshes on the GPU: the renderer draws the pose the model computed (scene/deform.h),
// re-uploads positions and normals only when a frame's pose changed, and what does not move renders the
// same in both frames.
#include "gpu_fixture.h"
#include "io/scene_io.h"
#include "render_helpers.h"
#include "scene/animation.h"
#include "scene/deform.h"
#include "scene/primitives.h"

#include <cmath>
#include <filesystem>

using namespace easel;
using namespace easel::testing;

namespace {

class DeformRender : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
        renderer = std::make_unique<render::Renderer>(*shaders);
    }
    Image render(const Scene& scene, const ViewCamera& cam, const char* target) {
        renderer->render(scene, cam, {cam.width, cam.height}, 1.0f);
        EXPECT_TRUE(shaders->diagnostics().empty()) << shaders->diagnostics().front().log;
        return renderer->readTarget(target);
    }
    std::unique_ptr<gpu::ShaderLibrary> shaders;
    std::unique_ptr<render::Renderer> renderer;
};

// Pixels that differ between a and b in columns [x0, x1).
int differing(const Image& a, const Image& b, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < a.channels; ++c)
                if (a.at(x, y, c) != b.at(x, y, c)) {
                    ++n;
                    break;
                }
    return n;
}

// Two boxes in one skinned mesh: the left one bound to joint 0 (still), the right one to joint 1, which an
// animation lifts by 1 over the first second.
Scene twoBoxSkin() {
    std::vector<glm::vec3> pos, nor;
    std::vector<std::array<uint32_t, 3>> tris;
    std::vector<glm::u16vec4> joints;
    for (int side = 0; side < 2; ++side) {
        Primitive box = makeBox(glm::vec3(1.0f));
        const auto base = static_cast<uint32_t>(pos.size());
        for (auto v : box.mesh.vertices()) {
            const auto& q = box.mesh.point(v);
            const auto& n = box.mesh.normal(v);
            pos.push_back({q[0] + (side ? 1.5f : -1.5f), q[1], q[2]});
            nor.push_back({n[0], n[1], n[2]});
            joints.push_back({static_cast<uint16_t>(side), 0, 0, 0});
        }
        for (const auto& t : box.triangles) tris.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    Scene s;
    Primitive p = makePrimitive(pos, nor, {}, tris);
    p.joints.resize(p.vertexCount());
    for (size_t v = 0; v < p.vertexCount(); ++v) p.joints[v] = joints[p.sourceVertex[v]];
    p.jointWeights.assign(p.vertexCount(), glm::vec4(1, 0, 0, 0));
    const int mesh = addObject(s, "boxes", std::move(p), glm::vec3(0.7f, 0.4f, 0.3f), glm::vec3(0.0f));
    const int joint0 = addSkin(s, mesh, 2);
    Animation a;
    AnimationSampler lift;
    lift.input = {0.0f, 1.0f};
    lift.output = {0, 0, 0, 0, 1, 0};
    a.samplers.push_back(lift);
    a.channels.push_back({0, joint0 + 1, AnimationPath::Translation});
    s.animations.push_back(a);
    s.stylization.style = "framework";
    return s;
}

} // namespace

TEST_F(DeformRender, SkinnedFramesDifferWhereTheJointMovesAndUploadOnlyChangedPoses) {
    Scene s = twoBoxSkin();
    applyAnimations(s, 0.0);
    const int w = 96, h = 48;
    const ViewCamera cam = frontView(s, w, h);
    const Image depth0 = render(s, cam, "depth");
    const Image colour0 = renderer->readTarget("colour");
    const render::UploadStats first = renderer->meshes().stats();
    EXPECT_EQ(first.primitivesUploaded, 1u);

    // The same frame again: no pose change, nothing uploaded, the same image.
    EXPECT_FALSE(applyAnimations(s, 0.0));
    const Image again = render(s, cam, "depth");
    EXPECT_EQ(renderer->meshes().stats().bytesUploaded, first.bytesUploaded);
    EXPECT_EQ(renderer->meshes().stats().poseUploads, first.poseUploads);
    EXPECT_EQ(differing(depth0, again, 0, w), 0);

    // Frame at t = 1: the right box is lifted; one pose upload of positions and normals.
    EXPECT_TRUE(applyAnimations(s, 1.0));
    const Image depth1 = render(s, cam, "depth");
    const Image colour1 = renderer->readTarget("colour");
    const render::UploadStats moved = renderer->meshes().stats();
    EXPECT_EQ(moved.poseUploads, first.poseUploads + 1);
    EXPECT_EQ(moved.primitivesUploaded, 1u);
    EXPECT_EQ(moved.bytesUploaded - first.bytesUploaded, 2 * s.meshes[0].primitives[0].vertexCount() * 12);
    dumpImage(colour0, "deform_skin_t0");
    dumpImage(colour1, "deform_skin_t1");
    EXPECT_EQ(differing(depth0, depth1, 0, w / 3), 0) << "the still box moved";
    EXPECT_GT(differing(depth0, depth1, 2 * w / 3, w), w * h / 20) << "the lifted box did not move";
    EXPECT_GT(differing(colour0, colour1, 2 * w / 3, w), w * h / 20);
}

TEST_F(DeformRender, MorphCubeFramesDifferWhileItsWeightsMove) {
    const std::string path = "/usr/share/assimp/models/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/"
                             "AnimatedMorphCube.gltf";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << path << " missing: install Debian's assimp-testmodels";
    Scene s = loadScene(path);
    s.stylization.style = "framework";
    auto range = animationTimeRange(s.animations);
    ASSERT_TRUE(range);
    applyAnimations(s, range->first);
    const ViewCamera cam = framedView(s, 64, 64);
    const Image a = render(s, cam, "depth");
    const size_t uploads = renderer->meshes().stats().poseUploads;
    applyAnimations(s, 0.5 * (range->first + range->second));
    const Image b = render(s, cam, "depth");
    EXPECT_EQ(renderer->meshes().stats().poseUploads, uploads + 1);
    EXPECT_GT(differing(a, b, 0, 64), 20);
    // Back to the first frame: the first image again.
    applyAnimations(s, range->first);
    EXPECT_EQ(differing(a, render(s, cam, "depth"), 0, 64), 0);
}
