// Editor-only drawing over the presented image: the selection outline sits just outside the selected
// objects (and only while something is selected), and the painted-channel overlay reads on any paint colour.
#include "gpu_fixture.h"
#include "render_helpers.h"
#include "scene/primitives.h"

using namespace easel;
using namespace easel::testing;

namespace {

class EditorOverlay : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
        renderer = std::make_unique<render::Renderer>(*shaders);
        scene = makeDemoScene();
        scene.stylization.style = "framework";
        camera = framedView(scene, 160, 100);
    }
    Image present(const render::DebugView& view, const std::vector<int>& selection) {
        renderer->render(scene, camera, {camera.width, camera.height}, 1.0f);
        render::Renderer::EditorOverlay overlay;
        overlay.scene = &scene;
        overlay.selection = selection;
        renderer->present(view, &overlay);
        EXPECT_TRUE(shaders->diagnostics().empty()) << shaders->diagnostics().front().log;
        return renderer->readPresented();
    }
    int node(const std::string& name) const {
        for (size_t i = 0; i < scene.nodes.size(); ++i)
            if (scene.nodes[i].name == name) return static_cast<int>(i);
        return -1;
    }
    static bool orange(glm::vec4 p) {
        return std::abs(p.r - 1.0f) < 0.08f && std::abs(p.g - 0.55f) < 0.1f && p.b < 0.2f;
    }
    std::unique_ptr<gpu::ShaderLibrary> shaders;
    std::unique_ptr<render::Renderer> renderer;
    Scene scene;
    ViewCamera camera;
};

} // namespace

TEST_F(EditorOverlay, SelectionOutlineRingsTheSelectedObjectOnly) {
    const int sphere = node("Sphere");
    ASSERT_GE(sphere, 0);
    render::DebugView view;
    Image none = present(view, {});
    Image selected = present(view, {sphere});
    int orangeNone = 0, orangeSelected = 0, outlineInsideSphere = 0;
    // The sphere's own pixels: its id through the colour target is not at hand, so use its projected centre
    // and radius from the world bounds.
    const auto& prim =
        scene.meshes[static_cast<size_t>(scene.nodes[static_cast<size_t>(sphere)].mesh)].primitives[0];
    glm::vec3 lo(1e9f), hi(-1e9f);
    const glm::mat4 world = scene.worldMatrices()[static_cast<size_t>(sphere)];
    for (auto v : prim.mesh.vertices()) {
        auto q = prim.mesh.point(v);
        glm::vec3 w(world * glm::vec4(q[0], q[1], q[2], 1.0f));
        lo = glm::min(lo, w), hi = glm::max(hi, w);
    }
    auto centre = camera.project((lo + hi) * 0.5f);
    ASSERT_TRUE(centre);
    const glm::vec2 c = glm::vec2(*centre) * glm::vec2(camera.width, camera.height);
    for (int y = 0; y < none.height; ++y)
        for (int x = 0; x < none.width; ++x) {
            orangeNone += orange(pixel(none, x, y));
            bool o = orange(pixel(selected, x, y));
            orangeSelected += o;
            if (o && glm::length(glm::vec2(x, y) - c) < 3.0f) ++outlineInsideSphere;
        }
    EXPECT_EQ(orangeNone, 0) << "no selection, no outline";
    EXPECT_GT(orangeSelected, 40) << "an outline around the sphere";
    EXPECT_EQ(outlineInsideSphere, 0) << "the outline sits outside the silhouette, not over the object";
    // Everything that is not outline is the same image.
    int otherChanges = 0;
    for (int y = 0; y < none.height; ++y)
        for (int x = 0; x < none.width; ++x)
            if (!orange(pixel(selected, x, y)) &&
                glm::length(pixel(selected, x, y) - pixel(none, x, y)) > 0.02f)
                ++otherChanges;
    EXPECT_LT(otherChanges, orangeSelected / 4) << "only the outline (and its antialiased rim) changes";
}

TEST_F(EditorOverlay, PaintedChannelOverlayReadsOnARedObject) {
    // Paint pigment density -1 (shown red) on the upper half of the red sphere: the overlay must tell the
    // painted half from the unpainted one, although both are red paint underneath.
    const int sphere = node("Sphere");
    ASSERT_GE(sphere, 0);
    auto& prim =
        scene.meshes[static_cast<size_t>(scene.nodes[static_cast<size_t>(sphere)].mesh)].primitives[0];
    const glm::mat4 world = scene.worldMatrices()[static_cast<size_t>(sphere)];
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (auto v : prim.mesh.vertices()) {
        auto q = prim.mesh.point(v);
        glm::vec3 w(world * glm::vec4(q[0], q[1], q[2], 1.0f));
        lo = glm::min(lo, w), hi = glm::max(hi, w);
    }
    const glm::vec3 mid = (lo + hi) * 0.5f;
    auto& values = prim.painted.ensure(ControlMap::Pigment, prim.vertexCount());
    for (auto v : prim.mesh.vertices()) {
        auto q = prim.mesh.point(v);
        glm::vec3 w(world * glm::vec4(q[0], q[1], q[2], 1.0f));
        if (w.y > mid.y) values[static_cast<size_t>(v.idx())].z = -1.0f;
    }
    render::DebugView view;
    view.overlayTarget = "pigmentCtrl";
    view.overlayComponent = 2;
    Image img = present(view, {});
    auto up = camera.project(mid + glm::vec3(0, (hi.y - mid.y) * 0.5f, 0));
    auto down = camera.project(mid - glm::vec3(0, (hi.y - mid.y) * 0.5f, 0));
    ASSERT_TRUE(up && down);
    auto at = [&](const glm::vec3& p) {
        return pixel(img, static_cast<int>(p.x * static_cast<float>(img.width)),
                     static_cast<int>(p.y * static_cast<float>(img.height)));
    };
    const glm::vec4 painted = at(*up), unpainted = at(*down);
    EXPECT_GT(glm::length(glm::vec3(painted) - glm::vec3(unpainted)), 0.3f)
        << "painted " << painted.r << "," << painted.g << "," << painted.b << " unpainted " << unpainted.r
        << "," << unpainted.g << "," << unpainted.b;
    EXPECT_GT(painted.r, painted.b + 0.4f) << "negative values read red";
}

// The display's view transform (an OCIO config's, as a 3D table) changes what the viewport shows of colour
// targets only: an inverting table shows 1 - colour; a control map shows as it is.
TEST_F(EditorOverlay, TheViewTransformAppliesToColourTargetsOnly) {
    render::DebugView view;
    const Image plain = present(view, {});
    render::DebugView control;
    control.target = "pigmentCtrl";
    const Image plainControl = present(control, {});
    const int n = 9;
    std::vector<float> lut;
    for (int b = 0; b < n; ++b)
        for (int g = 0; g < n; ++g)
            for (int r = 0; r < n; ++r)
                lut.insert(lut.end(),
                           {1.0f - r / float(n - 1), 1.0f - g / float(n - 1), 1.0f - b / float(n - 1), 1.0f});
    renderer->setViewTransform(lut, n);
    EXPECT_TRUE(renderer->hasViewTransform());
    const Image inverted = present(view, {});
    const Image invertedControl = present(control, {});
    ASSERT_EQ(plain.pixels.size(), inverted.pixels.size());
    double worst = 0.0;
    for (size_t i = 0; i < plain.pixels.size(); ++i)
        if (i % 4 != 3)
            worst = std::max(worst, double(std::abs(inverted.pixels[i] - (1.0f - plain.pixels[i]))));
    EXPECT_LE(worst, 2.0 / 255.0);
    EXPECT_EQ(invertedControl.pixels, plainControl.pixels);
    renderer->setViewTransform({}, 0);
    EXPECT_FALSE(renderer->hasViewTransform());
    EXPECT_EQ(present(view, {}).pixels, plain.pixels);
}
