#pragma once
// The scene model: nodes, meshes, materials, textures, cameras, lights and Easel's art-direction state.
// GL-free and ImGui-free: tested without a context.
#include "scene/animation.h"
#include "scene/camera_view.h"
#include "scene/control.h"
#include "scene/instance_serial.h"
#include "scene/kept_extensions.h"
#include "scene/material.h"
#include "scene/mesh.h"
#include "scene/param_value.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>
#include <string>
#include <vector>

namespace easel {

struct Transform {
    // glTF allows either TRS or a matrix; `useMatrix` remembers which the file used, for round trips.
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // w, x, y, z
    glm::vec3 scale{1.0f};
    bool useMatrix = false;
    glm::mat4 matrix{1.0f};
    glm::mat4 local() const;
};

struct Node {
    std::string name;
    Transform transform;
    int mesh = -1;
    int camera = -1;
    int light = -1;
    std::vector<int> children;
    bool visible = true;
    int skin = -1;              // index into Scene::skins, -1 = none (the mesh is drawn unskinned)
    std::vector<float> weights; // morph-target weights (glTF node.weights, animated); empty = the mesh's
    KeptExtensions extensions;  // the glTF node's other extensions, written back as they were
};

// A glTF skin: joint nodes and their inverse bind matrices. Joint matrices (scene/deform.h) are
// inverse(meshNodeWorld) * jointWorld * inverseBind, so the mesh node's own transform cancels out.
struct Skin {
    std::string name;
    std::vector<int> joints;                    // node indices
    std::vector<glm::mat4> inverseBindMatrices; // one per joint
    bool hasInverseBindMatrices = false;        // the file gave them (else identities), for round trips
    int skeleton = -1;                          // the file's skeleton root node (kept, not used), -1 = none
    KeptExtensions extensions;                  // the glTF skin's extensions, written back as they were
    friend bool operator==(const Skin&, const Skin&) = default;
};

struct Camera {
    std::string name;
    bool orthographic = false;
    float yfov = 0.8f;              // radians (perspective)
    float aspectRatio = 0.0f;       // 0 = use the viewport's
    float xmag = 1.0f, ymag = 1.0f; // orthographic half extents
    float znear = 0.01f;
    float zfar = 0.0f;         // 0 = infinite (perspective)
    KeptExtensions extensions; // the glTF camera's extensions, written back as they were
};

enum class LightType { Directional, Point, Spot };

struct Light {
    std::string name;
    LightType type = LightType::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f; // 0 = infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853982f;
    bool castShadows = true;
};

struct Texture {
    std::string name;
    std::string uri;                    // as written in the file (relative to it), empty when embedded
    std::string mimeType;               // "image/png", "image/jpeg"
    std::vector<unsigned char> encoded; // the encoded file bytes (PNG/JPEG), kept for lossless export
    int width = 0, height = 0, channels = 0;
    std::vector<unsigned char> pixels; // decoded 8-bit pixels, row 0 at the top
    int sampler = -1;                  // glTF sampler index in the source file, -1 = none
    // Sampler state (glTF/OpenGL enums; -1 = unset, 10497 = REPEAT), written back on export.
    int magFilter = -1, minFilter = -1;
    int wrapS = 10497, wrapT = 10497;
    // The glTF texture's extensions, written back as they were (not those that name an image: images are
    // rewritten, one per texture).
    KeptExtensions extensions;
};

// Keys on a declared parameter (style, framework or material attribute).
struct ParamKey {
    double time = 0.0;
    ParamValue value;
    Interpolation interpolation = Interpolation::Linear;
    friend bool operator==(const ParamKey&, const ParamKey&) = default;
};
struct ParamTrack {
    std::string target; // "style" or "material:<index>"
    std::string param;  // declared name
    std::vector<ParamKey> keys;
    friend bool operator==(const ParamTrack&, const ParamTrack&) = default;
};

struct Timeline {
    double fps = 24.0;
    int firstFrame = 1;
    int lastFrame = 120;
    double time = 0.0; // seconds
    // The file set the range (Easel's extension); else a render's default range is its playing clips'.
    bool fromFile = false;
};

// Easel's scene-level stylization state: the active style and every declared global value that differs
// from its default (framework parameters such as substrate and colour adjustments included).
struct Stylization {
    std::string style = "watercolor";
    ParamValues params;
    // Scene-wide control values (a style preset's "controls" section), so that a preset alone gives a
    // look: added to every painterly object's control values (N + M + P) in the scene pass.
    struct Controls {
        std::array<float, kControlChannelCount> offset{};  // per channel (ControlChannel::index())
        std::array<NoiseFx, kControlChannelCount> noise{}; // per channel; `enabled` switches each one on
        bool empty() const { return *this == Controls{}; }
        friend bool operator==(const Controls&, const Controls&) = default;
    } controls;
};

struct Scene {
    InstanceSerial serial; // which scene object this is: the renderer drops its GPU copies for another
    std::string name;
    std::vector<Node> nodes;
    std::vector<int> roots;
    // `roots` came from a glTF scene, even an empty one (nodes outside it stay unshown, and are saved so).
    // Otherwise the glTF exporter takes an empty `roots` (a scene built in code) as every parentless node.
    bool rootsFromFile = false;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Skin> skins;

    Stylization stylization;
    std::vector<ParamTrack> paramTracks;
    Timeline timeline;
    // The editor's orbit view when the scene was saved (EASEL extension "editorView"); the editor opens
    // with it instead of framing the scene.
    std::optional<OrbitCamera> editorView;
    // Named editor views (View > Bookmarks; EASEL extension "viewBookmarks"), saved with the scene.
    struct ViewBookmark {
        std::string name;
        OrbitCamera camera;
    };
    std::vector<ViewBookmark> viewBookmarks;
    std::vector<Animation> animations; // glTF node animations (scene/animation.h)

    // glTF extensions Easel does not interpret, written back as they were: the file's root `extensions`
    // (less KHR_lights_punctual and EASEL_stylization), the loaded scene object's, and those of the kept
    // names the file listed in extensionsRequired (docs/file-format.md, "Other extensions").
    KeptExtensions extensions, sceneExtensions;
    std::vector<std::string> extensionsRequired;

    std::vector<std::string> warnings; // import warnings, for `easel info` and the editor's log

    // World matrix of each node (identity for unreachable ones). Traverses from the roots.
    std::vector<glm::mat4> worldMatrices() const;
    // World-space bounds of all visible geometry; nullopt when there is none.
    struct Bounds {
        glm::vec3 min, max;
    };
    std::optional<Bounds> bounds() const;
    size_t triangleCount() const;
    size_t vertexCount() const;
};

} // namespace easel
