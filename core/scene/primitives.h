#pragma once
// Procedural primitives (sphere, box, plane, torus, cylinder) as OpenMesh primitives, and the bundled demo
// scene built from them. GL-free.
#include "scene/scene.h"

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

// The bundled demo: a still life of primitives on a ground plane, with a camera-free framing.
Scene makeDemoScene();

} // namespace easel
