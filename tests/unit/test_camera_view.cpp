// Scene cameras from a file: the projection follows the viewport's aspect, so a 16:9
// camera rendered 800x600 is not squeezed, and the file's framing stays in view.
#include "scene/camera_view.h"
#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace easel;

namespace {

// A point's projected position in 0..1 (x right, y down); the camera sits at the origin looking down -z.
glm::vec2 projected(const ViewCamera& v, glm::vec3 p) {
    auto q = v.project(p);
    EXPECT_TRUE(q.has_value());
    return q ? glm::vec2(q->x, q->y) : glm::vec2(-1.0f);
}

} // namespace

TEST(CameraView, PerspectiveUsesTheViewportAspectNotTheFiles) {
    Camera cam;
    cam.yfov = 0.8f;
    cam.aspectRatio = 16.0f / 9.0f;
    cam.znear = 0.1f;
    cam.zfar = 100.0f;
    // A square in front of the camera must stay square on screen, whatever the viewport.
    for (auto [w, h] :
         {std::pair{800, 600}, std::pair{800, 450}, std::pair{450, 800}, std::pair{1000, 300}}) {
        ViewCamera v = viewFromCamera(cam, glm::mat4(1.0f), w, h);
        glm::vec2 a = projected(v, {-0.5f, -0.5f, -5.0f}), b = projected(v, {0.5f, 0.5f, -5.0f});
        float widthPx = std::abs(b.x - a.x) * static_cast<float>(w);
        float heightPx = std::abs(b.y - a.y) * static_cast<float>(h);
        EXPECT_NEAR(widthPx / heightPx, 1.0f, 1e-3f) << w << "x" << h;
    }
}

TEST(CameraView, NarrowerViewportKeepsTheFilesHorizontalFraming) {
    Camera cam;
    cam.yfov = 0.8f;
    cam.aspectRatio = 16.0f / 9.0f;
    cam.znear = 0.1f;
    cam.zfar = 100.0f;
    // The point at the file's right frame edge (16:9, yfov 0.8) at depth 5.
    const float halfWidth = 5.0f * std::tan(0.4f) * cam.aspectRatio;
    ViewCamera wide = viewFromCamera(cam, glm::mat4(1.0f), 1600, 900);
    EXPECT_NEAR(projected(wide, {halfWidth, 0.0f, -5.0f}).x, 1.0f, 1e-4f);
    EXPECT_NEAR(wide.yfov, 0.8f, 1e-6f);
    // 4:3: the same point is still at the right edge; the vertical field grows instead.
    ViewCamera narrow = viewFromCamera(cam, glm::mat4(1.0f), 800, 600);
    EXPECT_NEAR(projected(narrow, {halfWidth, 0.0f, -5.0f}).x, 1.0f, 1e-4f);
    EXPECT_GT(narrow.yfov, 0.8f);
    // Wider than the file: the vertical field is the file's.
    ViewCamera wider = viewFromCamera(cam, glm::mat4(1.0f), 2000, 800);
    EXPECT_NEAR(wider.yfov, 0.8f, 1e-6f);
    EXPECT_NEAR(projected(wider, {0.0f, 5.0f * std::tan(0.4f), -5.0f}).y, 0.0f, 1e-4f);
}

TEST(CameraView, OrthographicFollowsTheViewportAspect) {
    Camera cam;
    cam.orthographic = true;
    cam.xmag = 4.0f;
    cam.ymag = 2.25f;
    cam.znear = 0.1f;
    cam.zfar = 100.0f;
    for (auto [w, h] : {std::pair{800, 600}, std::pair{800, 450}, std::pair{300, 900}}) {
        ViewCamera v = viewFromCamera(cam, glm::mat4(1.0f), w, h);
        glm::vec2 a = projected(v, {-1.0f, -1.0f, -5.0f}), b = projected(v, {1.0f, 1.0f, -5.0f});
        EXPECT_NEAR(std::abs(b.x - a.x) * static_cast<float>(w) /
                        (std::abs(b.y - a.y) * static_cast<float>(h)),
                    1.0f, 1e-3f)
            << w << "x" << h;
        // The file's horizontal half extent stays inside the view.
        EXPECT_LE(projected(v, {4.0f, 0.0f, -5.0f}).x, 1.0f + 1e-4f);
    }
}

// A camera that cannot show anything is named as such (the command line warns: its render is blank): a node
// scaled to 0, a singular matrix, a position of 3.4e38. An ordinary camera, and one far but reasonable, pass.
TEST(CameraView, DegenerateCamerasAreRecognised) {
    Camera cam;
    const glm::mat4 placed = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 5.0f));
    EXPECT_FALSE(degenerateCamera(viewFromCamera(cam, placed, 640, 360)));
    EXPECT_FALSE(
        degenerateCamera(viewFromCamera(cam, glm::translate(glm::mat4(1.0f), glm::vec3(1e7f)), 64, 64)));

    const auto zeroScale =
        degenerateCamera(viewFromCamera(cam, glm::scale(placed, glm::vec3(0.0f)), 640, 360));
    ASSERT_TRUE(zeroScale);
    EXPECT_NE(zeroScale->find("not finite"), std::string::npos) << *zeroScale;

    glm::mat4 singular = placed;
    singular[2] = singular[0]; // two equal axes: no inverse
    EXPECT_TRUE(degenerateCamera(viewFromCamera(cam, singular, 640, 360)));

    const auto far = degenerateCamera(
        viewFromCamera(cam, glm::translate(glm::mat4(1.0f), glm::vec3(3.4e38f, 0.0f, 0.0f)), 640, 360));
    ASSERT_TRUE(far);

    ViewCamera flat;
    flat.view = glm::scale(glm::mat4(1.0f), glm::vec3(1e-7f));
    const auto squeezed = degenerateCamera(flat);
    ASSERT_TRUE(squeezed);
    EXPECT_NE(squeezed->find("flat"), std::string::npos) << *squeezed;
}
