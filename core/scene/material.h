#pragma once
// Materials: glTF's PBR core (kept for round trips) plus Easel's painterly or proxy material.
#include "scene/kept_extensions.h"
#include "scene/param_value.h"

#include <glm/glm.hpp>

#include <array>
#include <string>

namespace easel {

enum class AlphaMode { Opaque, Mask, Blend };

struct TextureRef {
    int texture = -1; // index into Scene::textures, -1 = none
    int texCoord = 0;
    // KHR_texture_transform
    bool hasTransform = false;
    glm::vec2 offset{0.0f};
    glm::vec2 scale{1.0f};
    float rotation = 0.0f;
    float strength = 1.0f;     // scale for normal maps, strength for occlusion
    KeptExtensions extensions; // the texture reference's other extensions, written back as they were
    friend bool operator==(const TextureRef&, const TextureRef&) = default;
};

// Procedural noise that drives one control channel (NoiseFX).
enum class NoiseSpace { UV, Object, World };
struct NoiseFx {
    bool enabled = false;
    NoiseSpace space = NoiseSpace::Object; // seamless on any mesh (UV space shows the UV seams)
    float scale = 1.0f;
    float intensity = 1.0f;
    float shift = 0.0f;
    friend bool operator==(const NoiseFx&, const NoiseFx&) = default;
};

enum class MaterialKind { Painterly, Proxy };

struct Material {
    std::string name;
    // glTF core
    glm::vec4 baseColorFactor{1.0f};
    TextureRef baseColorTexture;
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    TextureRef metallicRoughnessTexture;
    TextureRef normalTexture;
    TextureRef occlusionTexture;
    TextureRef emissiveTexture;
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f; // KHR_materials_emissive_strength: multiplies factor x texture
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;

    // Easel (EASEL_stylization on the material)
    MaterialKind kind = MaterialKind::Painterly;
    ParamValues painterly;         // declared painterly/proxy attributes, non-defaults only
    std::array<NoiseFx, 12> noise; // per control channel (ControlChannel::index())
    TextureRef specularTexture;    // painterly specular map
    TextureRef cookieTexture;      // proxy cookie (alpha)
    // The material's other glTF extensions (KHR_materials_clearcoat, _specular, _transmission ...), written
    // back as they were; texture indices in them stay valid because textures are never renumbered.
    KeptExtensions extensions;
    friend bool operator==(const Material&, const Material&) = default;
};

} // namespace easel
