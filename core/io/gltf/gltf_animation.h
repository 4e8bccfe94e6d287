#pragma once
// glTF 2.0 animations <-> Scene::animations (scene/animation.h): node translation, rotation, scale and
// morph-target weights channels with STEP, LINEAR and CUBICSPLINE samplers. Called from gltf_import.cpp
// and gltf_export.cpp (the scene's meshes must be read first: a weights channel needs its node's morph
// target count).
#include "io/gltf/tinygltf_config.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <vector>

namespace easel {

// Reads model.animations into scene.animations (the scene's nodes are the file's, in the same order).
// Throws std::runtime_error naming the JSON pointer and the problem (bad accessor, sampler or node).
// Adds a warning per channel that is skipped (an unknown path).
void importAnimations(const tinygltf::Model& model, Scene& scene);

// Adds a float accessor (`components` per element) holding `data` to the file being written; returns its
// index. `minMax` asks for the accessor's min and max (glTF requires them on sampler inputs).
using AddFloatAccessor = std::function<int(const std::vector<float>& data, int components, bool minMax)>;

// The "animations" array for scene.animations (empty when there are none).
nlohmann::json exportAnimations(const Scene& scene, const AddFloatAccessor& addAccessor);

} // namespace easel
