#pragma once
// Material declarations: every attribute of the painterly material and of proxy materials, declared once
// (name, label, default, hard and soft range, group) like style parameters, so the material panel,
// material presets and EASEL_stylization all read the same list. Also the material's compile-time
// switches, as the define set that selects its shader variant.
//
// Values live in Material::painterly (non-defaults only); read them with paramNumber/paramBool/... and
// the declaration from painterlyParams()/proxyParams().
#include "scene/material.h"
#include "style/param.h"

#include <string>
#include <vector>

namespace easel {

struct Scene;

// Attribute names of the painterly material, for code that reads them (the renderer, the importer).
namespace painterly {
inline constexpr const char* kReflectanceModel = "reflectanceModel"; // Enum: lambert, halfLambert, ...
inline constexpr const char* kSpecularModel = "specularModel";       // Enum: none, blinn, ward
inline constexpr const char* kTransparent = "transparent";           // Bool switch
inline constexpr const char* kReceiveShadows = "receiveShadows";     // Bool switch
inline constexpr const char* kCastShadows = "castShadows";           // Bool (shadow pass membership)
inline constexpr const char* kFlipBackFaces = "flipBackFaces";       // Bool switch
inline constexpr const char* kAlbedoTexture = "albedoTexture";       // Bool: use the base colour texture
inline constexpr const char* kNormalMap = "normalMap";               // Bool: use the normal texture
inline constexpr const char* kSpecularMap = "specularMap";           // Bool: use the specular texture
inline constexpr const char* kAlphaMask = "alphaMask";               // Bool switch
inline constexpr const char* kAlphaMaskCutoff = "alphaMaskCutoff";   // Float
} // namespace painterly

namespace proxy {
inline constexpr const char* kFeathering = "feathering";     // Float exponent f in saturate(N.V)^f
inline constexpr const char* kCookie = "cookie";             // Bool: use the cookie texture
inline constexpr const char* kCookieInvert = "cookieInvert"; // Bool
} // namespace proxy

// The painterly material's attributes (reference section 5), in panel order.
const ParamSet& painterlyParams();
// A proxy material's attributes (feathering, cookie).
const ParamSet& proxyParams();
// The set for a material kind.
const ParamSet& materialParams(MaterialKind kind);

// Parameters of one NoiseFX channel, declared like every other value: enabled (Bool), space (Enum uv,
// object, world), scale, intensity, shift. Used by material presets and the NoiseFX panel.
const ParamSet& noiseParams();
const char* noiseSpaceName(NoiseSpace s); // "uv", "object", "world"
bool parseNoiseSpace(const std::string& name, NoiseSpace& out);

// Kind names in files: "painterly", "proxy".
const char* materialKindName(MaterialKind k);
bool parseMaterialKind(const std::string& name, MaterialKind& out);

// The material's compile-time switches as a sorted, duplicate-free list of preprocessor define names.
// Two materials with the same switches give the same list, so the renderer can key its program cache on
// it; a change of any value that is a uniform (a colour, a roll-off, a NoiseFX scale) leaves it unchanged.
// The renderer adds its own global defines (light count, vertex controls present) to the key.
//
// Defines (the GLSL side is the renderer's):
//   MATERIAL_PAINTERLY | MATERIAL_PROXY      which material shader
//   Painterly only:
//   REFLECTANCE_LAMBERT | REFLECTANCE_HALF_LAMBERT | REFLECTANCE_EXTENDED_LAMBERT |
//   REFLECTANCE_ANGULAR_LAMBERT
//                                            exactly one, from reflectanceModel
//   SPECULAR_BLINN | SPECULAR_WARD           from specularModel (neither for "none")
//   USE_SPECULAR_MAP                         a specular model is on, specularMap is on and a texture is set
//   USE_TRANSPARENCY                         transparent is on (transparency and transparentTint apply)
//   USE_SHADOWS                              receiveShadows is on and the scene has a directional or spot
//                                            light that casts shadows
//   FLIP_BACK_FACES                          flipBackFaces is on: back faces shade with the normal flipped
//   USE_ALBEDO_TEXTURE                       albedoTexture is on and baseColorTexture is a valid texture
//   USE_NORMAL_MAP                           normalMap is on and normalTexture is a valid texture
//   USE_ALPHA_MASK                           alphaMask is on (fragments with alpha < alphaMaskCutoff discard)
//   Proxy only:
//   USE_COOKIE                               cookie is on and cookieTexture is a valid texture
//   Both kinds:
//   USE_NOISE                                at least one NoiseFX channel is enabled
//   NOISE_<CHANNEL>_UV | NOISE_<CHANNEL>_OBJECT | NOISE_<CHANNEL>_WORLD
//                                            per enabled NoiseFX channel and its space; <CHANNEL> is the
//                                            canonical channel name upper-cased with '.' -> '_' and camel
//                                            humps split, e.g. NOISE_PIGMENT_DENSITY_UV,
//                                            NOISE_SUBSTRATE_U_INCLINATION_WORLD
std::vector<std::string> materialDefines(const Material& material, const Scene& scene);

// Validates every value in material.painterly against the declarations of its kind: values are clamped
// into range (one warning each), unknown names are removed (one warning each). Returns an error message
// (naming the attribute and the problem) and changes nothing when a value has the wrong type.
std::optional<std::string> validateMaterialParams(Material& material, std::vector<std::string>& warnings);

// Removes values equal to their declared default (Material::painterly keeps non-defaults only).
void dropDefaultMaterialParams(Material& material);

// Maps a glTF material's alpha and double-sidedness onto the painterly switches, for importers:
// alphaMode MASK -> alphaMask on with alphaMaskCutoff = alphaCutoff; BLEND -> transparent on;
// doubleSided -> flipBackFaces on. Base colour and textures are read from the glTF fields directly.
void painterlyFromGltf(Material& material);

} // namespace easel
