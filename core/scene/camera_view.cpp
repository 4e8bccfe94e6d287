#include "scene/camera_view.h"

#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace easel {

glm::vec3 ViewCamera::position() const {
    return glm::vec3(glm::inverse(view)[3]);
}

glm::vec3 ViewCamera::forward() const {
    return -glm::normalize(glm::vec3(glm::inverse(view)[2]));
}

Ray ViewCamera::rayThrough(glm::vec2 n) const {
    glm::vec2 ndc(n.x * 2.0f - 1.0f, 1.0f - n.y * 2.0f);
    glm::mat4 inv = glm::inverse(projection * view);
    glm::vec4 a = inv * glm::vec4(ndc, -1.0f, 1.0f);
    glm::vec4 b = inv * glm::vec4(ndc, 1.0f, 1.0f);
    glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w;
    glm::vec3 d = pb - pa;
    float len = glm::length(d);
    return {pa, len > 0.0f ? d / len : forward()};
}

float ViewCamera::pixelsToWorld(float pixels, float depth) const {
    float viewHeight = orthographic ? orthoHeight : 2.0f * std::max(depth, 0.0f) * std::tan(yfov * 0.5f);
    return pixels * viewHeight / static_cast<float>(std::max(height, 1));
}

std::optional<glm::vec3> ViewCamera::project(glm::vec3 world) const {
    glm::vec4 v = view * glm::vec4(world, 1.0f);
    glm::vec4 c = projection * v;
    if (c.w <= 0.0f) return std::nullopt;
    glm::vec3 ndc = glm::vec3(c) / c.w;
    return glm::vec3(ndc.x * 0.5f + 0.5f, 0.5f - ndc.y * 0.5f, -v.z);
}

void OrbitCamera::orbit(float dx, float dy) {
    yaw += dx;
    pitch = std::clamp(pitch + dy, -1.55f, 1.55f);
}

namespace {
glm::vec3 orbitDirection(float yaw, float pitch) {
    // From the target towards the eye.
    return glm::vec3(std::cos(pitch) * std::sin(yaw), -std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}
} // namespace

void OrbitCamera::pan(float dxPixels, float dyPixels, int viewportHeight) {
    glm::vec3 back = orbitDirection(yaw, pitch);
    glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), back));
    glm::vec3 up = glm::cross(back, right);
    float worldPerPixel =
        2.0f * distance * std::tan(yfov * 0.5f) / static_cast<float>(std::max(viewportHeight, 1));
    target += (-dxPixels * right + dyPixels * up) * worldPerPixel;
}

void OrbitCamera::dolly(float amount) {
    distance = std::clamp(distance * std::exp(-amount), 1e-6f, 1e9f);
}

void OrbitCamera::frame(glm::vec3 lo, glm::vec3 hi) {
    target = (lo + hi) * 0.5f;
    float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-6f);
    // The bounding sphere is conservative: 0.9 of the distance that contains it keeps the scene in view.
    distance = radius / std::sin(yfov * 0.5f) * 0.9f;
}

ViewCamera OrbitCamera::view(int width, int height, float sceneRadius) const {
    ViewCamera v;
    v.width = std::max(width, 1);
    v.height = std::max(height, 1);
    glm::vec3 eye = target + orbitDirection(yaw, pitch) * distance;
    v.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    float aspect = static_cast<float>(v.width) / static_cast<float>(v.height);
    float r = std::max(sceneRadius, 1e-6f);
    v.zfar = distance + 2.0f * r + distance * 0.5f;
    v.znear = std::max(v.zfar * 1e-5f, std::max(distance - 2.0f * r, v.zfar * 1e-4f));
    v.yfov = yfov;
    v.orthographic = orthographic;
    if (orthographic) {
        v.orthoHeight = 2.0f * distance * std::tan(yfov * 0.5f);
        float h = v.orthoHeight * 0.5f;
        v.projection = glm::ortho(-h * aspect, h * aspect, -h, h, 0.0f, v.zfar + distance);
        v.znear = 0.0f;
    } else {
        v.projection = glm::perspective(yfov, aspect, v.znear, v.zfar);
    }
    return v;
}

ViewCamera viewFromCamera(const Camera& camera, const glm::mat4& world, int width, int height) {
    ViewCamera v;
    v.width = std::max(width, 1);
    v.height = std::max(height, 1);
    v.view = glm::inverse(world);
    // Always the viewport's aspect, so nothing is squeezed. Where the file states an aspect and the viewport
    // is narrower than it, the field of view widens vertically so that the file's horizontal framing stays
    // in view (fit, no letterbox); where the viewport is wider, the file's vertical field is kept and more
    // shows at the sides.
    const float aspect = static_cast<float>(v.width) / static_cast<float>(v.height);
    v.znear = std::max(camera.znear, 1e-6f);
    v.zfar = camera.zfar > v.znear ? camera.zfar : v.znear * 1e6f;
    v.orthographic = camera.orthographic;
    v.yfov = camera.yfov;
    if (camera.orthographic) {
        float ymag = std::max(std::max(camera.ymag, camera.xmag / aspect), 1e-9f);
        v.orthoHeight = 2.0f * ymag;
        v.projection = glm::ortho(-ymag * aspect, ymag * aspect, -ymag, ymag, v.znear, v.zfar);
    } else {
        if (camera.aspectRatio > 0.0f && aspect < camera.aspectRatio) {
            float t = std::tan(0.5f * camera.yfov) * camera.aspectRatio / aspect;
            v.yfov = 2.0f * std::atan(t);
        }
        v.projection = glm::perspective(v.yfov, aspect, v.znear, v.zfar);
    }
    return v;
}

std::optional<std::string> degenerateCamera(const ViewCamera& camera) {
    auto finite = [](const glm::mat4& m) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(m[c][r])) return false;
        return true;
    };
    if (!finite(camera.view))
        return std::string("its view matrix is not finite (a camera node scaled to 0 or a singular matrix?)");
    if (!finite(camera.projection)) return std::string("its projection is not finite");
    const double det = glm::determinant(glm::dmat3(camera.view));
    if (!std::isfinite(det) || std::abs(det) < 1e-18)
        return std::string("its view squeezes space flat (determinant ") + std::to_string(det) + ")";
    const glm::vec3 p = camera.position();
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        glm::length(glm::dvec3(p)) > 1e30)
        return std::string("it is placed beyond 1e30 units from the origin");
    if (!finite(camera.projection * camera.view)) return std::string("its view-projection overflows");
    return std::nullopt;
}

std::optional<ViewCamera> firstSceneCamera(const Scene& scene, int width, int height) {
    auto world = scene.worldMatrices();
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        int c = scene.nodes[i].camera;
        if (c >= 0 && static_cast<size_t>(c) < scene.cameras.size())
            return viewFromCamera(scene.cameras[static_cast<size_t>(c)], world[i], width, height);
    }
    return std::nullopt;
}

std::optional<ViewCamera> nodeCamera(const Scene& scene, int node, int width, int height) {
    if (node < 0 || static_cast<size_t>(node) >= scene.nodes.size()) return std::nullopt;
    const int c = scene.nodes[static_cast<size_t>(node)].camera;
    if (c < 0 || static_cast<size_t>(c) >= scene.cameras.size()) return std::nullopt;
    return viewFromCamera(scene.cameras[static_cast<size_t>(c)],
                          scene.worldMatrices()[static_cast<size_t>(node)], width, height);
}

OrbitCamera framedCamera(const Scene& scene) {
    OrbitCamera cam;
    if (auto b = scene.bounds()) cam.frame(b->min, b->max);
    return cam;
}

} // namespace easel
