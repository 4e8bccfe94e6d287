#pragma once
// Procedural primitives (sphere, box, plane, torus, cylinder) as OpenMesh primitives, and the bundled demo
// scene built from them. GL-free.
#include "scene/camera_view.h"
#include "scene/scene.h"

#include <optional>
#include <string>

namespace easel {

Primitive makeSphere(float radius, int segments = 48, int rings = 24);
Primitive makeBox(glm::vec3 size);
Primitive makePlane(float width, float depth, int divisions = 1);
Primitive makeTorus(float major, float minor, int segments = 64, int sides = 24);
Primitive makeCylinder(float radius, float height, int segments = 48);

// Builds a primitive from an indexed triangle list (positions, normals, uvs). Every triangle is kept: faces
// OpenMesh refuses (non-manifold) get duplicated vertices, recorded in sourceVertex.
Primitive makePrimitive(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                        const std::vector<glm::vec2>& uvs,
                        const std::vector<std::array<uint32_t, 3>>& triangles);

// Adds a node with a one-primitive mesh and a material of the given colour; returns the node index.
int addObject(Scene& scene, const std::string& name, Primitive primitive, glm::vec3 colour,
              glm::vec3 translation, glm::vec3 scale = glm::vec3(1.0f));

// Adds a node with a one-primitive mesh and a new proxy material (MaterialKind::Proxy, default attributes);
// returns the node index. A proxy writes only control values (see docs/materials.md).
int addProxy(Scene& scene, const std::string& name, Primitive primitive, glm::vec3 translation,
             glm::vec3 scale = glm::vec3(1.0f));

// A proxy primitive by shape name: "sphere", "box" or "plane" (unit size; nullopt for other names).
std::optional<Primitive> makeProxyPrimitive(const std::string& shape);

// The lens proxy: a camera-facing plane (normal toward the camera) placed just beyond the near plane and
// sized to cover the whole view of `camera` with a margin, with a proxy material without feathering, so
// that its painted values and NoiseFX act over the whole image. When `cameraNode` is a camera node of the
// scene, the lens becomes its child (it follows the camera); otherwise it is a root placed in world space.
// Returns the node index.
int addLensProxy(Scene& scene, const ViewCamera& camera, int cameraNode = -1,
                 const std::string& name = "LensProxy");

// The bundled demo: a still life of primitives on a ground plane, with a camera-free framing.
Scene makeDemoScene();

// A material preview (preset thumbnails): a sphere with `material` under `stylization`, seen by a camera
// node, lit by a warm key light from the upper left front and a cool rim light from behind on the right, so
// that shading, specular, dilution and noise show. A material that keeps glTF's white base takes a coloured
// one; a proxy material is a slightly larger sphere around a painterly one, whose control values it changes.
Scene makeMaterialPreviewScene(const Stylization& stylization, const Material& material);

} // namespace easel
