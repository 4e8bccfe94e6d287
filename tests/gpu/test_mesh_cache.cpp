// The renderer's GPU copies are keyed by the address of a primitive (render::MeshCache) and by the scene it
// draws. A freed primitive's or scene's address is soon reused: a new object there must be uploaded for
// itself (Primitive::serial, Scene::serial), never drawn with the freed one's buffers.
#include "gpu/shader_library.h"
#include "gpu_fixture.h"
#include "render/mesh_cache.h"
#include "render/renderer.h"
#include "render_helpers.h"
#include "scene/primitives.h"

#include <algorithm>
#include <cmath>
#include <optional>

using namespace easel;
using namespace easel::testing;

namespace {

class MeshCacheTest : public GpuTest {};

} // namespace

TEST_F(MeshCacheTest, ANewPrimitiveAtAFreedOnesAddressIsUploadedForItself) {
    render::MeshCache cache;
    std::optional<Primitive> slot(makeBox(glm::vec3(1.0f)));
    const Primitive* address = &*slot;
    EXPECT_EQ(cache.get(*slot).vertexCount, slot->vertexCount());
    cache.get(*slot); // the same object: nothing uploaded
    EXPECT_EQ(cache.stats().primitivesUploaded, 1u);

    slot.reset();
    slot.emplace(makeSphere(1.0f, 16, 8));
    ASSERT_EQ(&*slot, address); // the same storage, another primitive
    ASSERT_NE(slot->vertexCount(), makeBox(glm::vec3(1.0f)).vertexCount());
    EXPECT_EQ(cache.get(*slot).vertexCount, slot->vertexCount());
    EXPECT_EQ(cache.stats().primitivesUploaded, 2u);
    EXPECT_EQ(cache.stats().staleReplaced, 1u);

    // Assigned over (as an undo that restores a copy does): another primitive as well.
    *slot = makeTorus(1.0f, 0.3f, 12, 6);
    EXPECT_EQ(cache.get(*slot).vertexCount, slot->vertexCount());
    EXPECT_EQ(cache.stats().primitivesUploaded, 3u);
    EXPECT_EQ(cache.size(), 1u); // replaced in place, not added

    // A painted range of the replaced primitive's map is not written into the new one's copy.
    Primitive other = makeBox(glm::vec3(1.0f));
    other.painted.ensure(ControlMap::Pigment, other.vertexCount());
    const size_t ranges = cache.stats().controlRangeUploads;
    cache.updateControls(other, ControlMap::Pigment, 0, 1); // not in the cache: uploaded in full when drawn
    EXPECT_EQ(cache.stats().controlRangeUploads, ranges);
}

// What the extremes tests had hit: each case builds a new scene and renders it with the same renderer; the
// new scene's primitives came at the freed scene's addresses, so its painted values never reached the GPU.
TEST_F(MeshCacheTest, ARendererGivenAnotherSceneDrawsThatScenesPaintedValues) {
    gpu::ShaderLibrary shaders(shaderRoot());
    render::Renderer renderer(shaders);
    renderer.setTargetSharing(false);
    const int w = 48, h = 27;
    std::optional<Scene> scene(makeDemoScene());
    renderer.render(*scene, framedView(*scene, w, h), {w, h}, 1.0f);
    const size_t uploads = renderer.meshes().stats().primitivesUploaded;
    EXPECT_GT(uploads, 0u);

    scene.reset();
    scene.emplace(makeDemoScene());
    for (Mesh& m : scene->meshes)
        for (Primitive& p : m.primitives) {
            auto& v = p.painted.ensure(ControlMap::Pigment, p.vertexCount());
            std::fill(v.begin(), v.end(), glm::vec3(0.5f, -0.25f, 0.75f));
        }
    renderer.render(*scene, framedView(*scene, w, h), {w, h}, 1.0f);
    EXPECT_EQ(renderer.meshes().stats().primitivesUploaded, 2 * uploads); // every primitive again
    const Image ctrl = renderer.readTarget("pigmentCtrl"), colour = renderer.readTarget("colour");
    size_t covered = 0, painted = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (colour.at(x, y, 3) < 1.0f) continue; // objects only
            ++covered;
            painted += std::abs(ctrl.at(x, y, 0) - 0.5f) < 1e-3f &&
                       std::abs(ctrl.at(x, y, 1) + 0.25f) < 1e-3f &&
                       std::abs(ctrl.at(x, y, 2) - 0.75f) < 1e-3f;
        }
    EXPECT_GT(covered, 100u);
    EXPECT_EQ(painted, covered);

    // The same scene object again: nothing is uploaded.
    renderer.render(*scene, framedView(*scene, w, h), {w, h}, 1.0f);
    EXPECT_EQ(renderer.meshes().stats().primitivesUploaded, 2 * uploads);
}
