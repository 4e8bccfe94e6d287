#pragma once
// The camera as the viewport sees it (GL-free): matrices, viewport size, rays through pixels.
// Shared by the renderer, the brush and scripts.
#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace easel {

struct Scene;
struct Camera;

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction; // unit length
};

struct ViewCamera {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    int width = 1, height = 1; // viewport in pixels
    bool orthographic = false;
    float znear = 0.1f, zfar = 100.0f;
    float yfov = 0.8f;        // perspective, radians
    float orthoHeight = 2.0f; // orthographic: full view height in world units

    glm::vec3 position() const;
    glm::vec3 forward() const;
    // Ray through a point given in normalised viewport coordinates (0..1, origin top left).
    Ray rayThrough(glm::vec2 normalized) const;
    // World units covered by `pixels` at view distance `depth` (perspective) or anywhere (orthographic).
    float pixelsToWorld(float pixels, float depth) const;
    // Normalised viewport coordinates (0..1, top left) and view depth of a world point; nullopt if behind.
    std::optional<glm::vec3> project(glm::vec3 world) const;
};

// The editor's Maya-style camera: orbit around a target (Alt+LMB), pan (Alt+MMB), dolly (Alt+RMB, wheel).
struct OrbitCamera {
    glm::vec3 target{0.0f};
    float distance = 10.0f;
    float yaw = 0.6f;     // radians around +Y
    float pitch = -0.35f; // radians, negative looks down
    float yfov = 0.8f;
    bool orthographic = false;

    void orbit(float dx, float dy); // radians
    void pan(float dxPixels, float dyPixels, int viewportHeight);
    void dolly(float amount); // > 0 moves closer (multiplicative)
    // Frames a world-space box so it fills the view.
    void frame(glm::vec3 boundsMin, glm::vec3 boundsMax);
    // Near/far planes follow the distance and the scene size so tiny and huge scenes keep their precision.
    ViewCamera view(int width, int height, float sceneRadius) const;
};

// A viewport camera from a glTF camera placed by a node's world matrix. The projection always has the
// viewport's aspect (never the file's, which would squeeze the image); a viewport narrower than the file's
// aspect widens the vertical field so the file's horizontal framing stays in view.
ViewCamera viewFromCamera(const Camera& camera, const glm::mat4& world, int width, int height);

// Why a camera cannot show anything, or nullopt when it can: a view or projection matrix that is not finite
// (a node scaled to 0 has no inverse; a position of 3.4e38 overflows), a view that squeezes space flat, or
// a position so far out that float precision leaves no depth (beyond 1e30). A render through such a camera
// is blank: the command line warns with this text.
std::optional<std::string> degenerateCamera(const ViewCamera& camera);

// The scene's first camera (by node order) as a ViewCamera, if it has one.
std::optional<ViewCamera> firstSceneCamera(const Scene& scene, int width, int height);
// The camera of node `node` as a ViewCamera; nullopt when the node holds no valid camera.
std::optional<ViewCamera> nodeCamera(const Scene& scene, int node, int width, int height);

// A camera that frames the whole scene from the default orbit direction.
OrbitCamera framedCamera(const Scene& scene);

} // namespace easel
