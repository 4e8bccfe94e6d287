#include "style/material_decl.h"

#include "scene/control.h"
#include "scene/scene.h"

#include <algorithm>
#include <cctype>

namespace easel {
namespace {

ParamDecl number(std::string name, std::string label, double def, double hardMin, double hardMax,
                 double softMin, double softMax, std::string group, std::string unit = "") {
    return floatParam(std::move(name), std::move(label), def, hardMin, hardMax, softMin, softMax,
                      std::move(unit), std::move(group));
}

ParamDecl unit01(std::string name, std::string label, double def, std::string group) {
    return number(std::move(name), std::move(label), def, 0.0, 1.0, 0.0, 1.0, std::move(group));
}

ParamSet makePainterly() {
    using namespace painterly;
    const std::string shading = "Shading", paint = "Painterly", highlight = "Highlight",
                      specular = "Specular", transparency = "Transparency", textures = "Textures",
                      geometry = "Geometry";
    ParamSet d({
        // Shading: the light response that the painterly colour chain starts from.
        enumParam(kReflectanceModel, "Reflectance model",
                  {"lambert", "halfLambert", "extendedLambert", "angularLambert"}, "lambert", shading),
        colorParam("colorTint", "Colour tint", glm::vec3(1.0f), shading),
        unit01("diffuseFactor", "Diffuse factor", 0.2, shading),
        colorParam("shadeColor", "Shade colour", glm::vec3(0.0f), shading),
        boolParam("shadeOverride", "Shade override", false, shading),
        unit01("shadeWrap", "Shade wrap", 0.0, shading),
        // Painterly colour: cangiante (hue shift toward light) and dilution (toward the dilute colour).
        number("cangiante", "Cangiante", 0.2, -1.0, 1.0, 0.0, 1.0, paint),
        unit01("cangianteArea", "Cangiante area", 1.0, paint),
        colorParam("diluteColor", "Dilute colour", glm::vec3(1.0f), paint),
        unit01("dilutePaint", "Dilute paint", 0.8, paint),
        unit01("diluteArea", "Dilute area", 1.0, paint),
        // Painterly highlight (diluted paint in the brightest light), written to the specular target.
        unit01("highlightRollOff", "Highlight roll-off", 0.0, highlight),
        unit01("highlightTransparency", "Highlight transparency", 0.0, highlight),
        // Specular reflection.
        enumParam(kSpecularModel, "Specular model", {"none", "blinn", "ward"}, "none", specular),
        colorParam("specularColor", "Specular colour", glm::vec3(1.0f), specular),
        number("specularRollOff", "Specular roll-off", 0.3, 0.001, 1.0, 0.01, 1.0, specular),
        number("specularRollOffU", "Specular roll-off U", 0.3, 0.001, 1.0, 0.01, 1.0, specular),
        number("specularRollOffV", "Specular roll-off V", 0.3, 0.001, 1.0, 0.01, 1.0, specular),
        unit01("specularDiffusion", "Specular diffusion", 0.0, specular),
        unit01("specularTransparency", "Specular transparency", 0.0, specular),
        boolParam(kSpecularMap, "Specular map", true, specular),
        // Transparency.
        boolParam(kTransparent, "Transparent", false, transparency),
        unit01("transparency", "Transparency", 0.0, transparency),
        colorParam("transparentTint", "Transparent tint", glm::vec3(1.0f), transparency),
        // Textures.
        boolParam(kAlbedoTexture, "Albedo texture", true, textures),
        boolParam(kNormalMap, "Normal map", true, textures),
        number("bumpDepth", "Bump depth", 1.0, -5.0, 5.0, -5.0, 5.0, textures),
        boolParam("invertU", "Invert U", false, textures),
        boolParam("invertV", "Invert V", false, textures),
        boolParam(kAlphaMask, "Alpha mask", false, textures),
        unit01(kAlphaMaskCutoff, "Alpha mask cutoff", 0.5, textures),
        // Geometry and shadows.
        boolParam(kFlipBackFaces, "Flip back faces", false, geometry),
        boolParam(kCastShadows, "Cast shadows", true, geometry),
        boolParam(kReceiveShadows, "Receive shadows", true, geometry),
    });
    d.describe({
        {kReflectanceModel,
         "How light wraps around the form: Lambert is plain, half Lambert softer, the extended "
         "and angular models flatten the shading as paint does."},
        {"colorTint", "Tints the object's colour (multiplies the base colour)."},
        {"diffuseFactor", "How much the light shades the colour: 0 is flat paint, 1 full modelling."},
        {"shadeColor", "The colour the shaded side turns toward."},
        {"shadeOverride", "Paints the shaded side in the shade colour instead of a darker base colour."},
        {"shadeWrap", "Lets the shade creep further around into the light."},
        {"cangiante",
         "Shifts the hue toward the light in lit areas, as painters lighten with a brighter hue."},
        {"cangianteArea", "How far from the brightest light the cangiante hue shift reaches."},
        {"diluteColor", "The colour lit areas are diluted toward (usually the paper's)."},
        {"dilutePaint", "How much lit areas are diluted: paint thins out in the light."},
        {"diluteArea", "How far from the brightest light the dilution reaches."},
        {"highlightRollOff",
         "Size of the painterly highlight, where paint is left out in the brightest light."},
        {"highlightTransparency", "How much paper shows through the painterly highlight."},
        {kSpecularModel,
         "The shape of shiny reflections: none, Blinn (round), or Ward (stretched, brushed)."},
        {"specularColor", "The colour of shiny reflections."},
        {"specularRollOff", "Size of the shiny reflection: small is glossy, large is satin."},
        {"specularRollOffU", "Ward only: the reflection's size along the surface's U direction."},
        {"specularRollOffV", "Ward only: the reflection's size along the surface's V direction."},
        {"specularDiffusion", "Softens the edge of the shiny reflection."},
        {"specularTransparency", "Lets the colour underneath show through the shiny reflection."},
        {kSpecularMap, "Uses the material's specular texture, where it has one."},
        {kTransparent, "Makes the object see-through (compiles a transparent variant)."},
        {"transparency", "How see-through the object is."},
        {"transparentTint", "The colour seen through the object."},
        {kAlbedoTexture, "Uses the material's colour texture, where it has one."},
        {kNormalMap, "Uses the material's normal map for surface detail, where it has one."},
        {"bumpDepth", "How deep the normal map's detail looks; negative inverts it."},
        {"invertU", "Flips the normal map's U direction (for maps made the other way round)."},
        {"invertV", "Flips the normal map's V direction."},
        {kAlphaMask, "Cuts the object out where its texture's alpha is below the cutoff (leaves, fences)."},
        {kAlphaMaskCutoff, "The alpha below which the alpha mask cuts the object away."},
        {kFlipBackFaces, "Lights back faces as if they faced the camera (open or single-sided meshes)."},
        {kCastShadows, "Whether the object casts shadows on others."},
        {kReceiveShadows, "Whether shadows fall on the object."},
    });
    return d;
}

ParamSet makeProxy() {
    using namespace proxy;
    const std::string g = "Proxy";
    ParamSet d({
        number(kFeathering, "Feathering", 1.0, 0.0, 64.0, 0.0, 8.0, g),
        boolParam(kCookie, "Cookie texture", true, g),
        boolParam(kCookieInvert, "Invert cookie", false, g),
        number("controlScale", "Control scale", 1.0, -10.0, 10.0, 0.0, 2.0, g),
    });
    d.describe({
        {kFeathering,
         "Softens the proxy's effect toward its silhouette, so it fades in instead of ending hard."},
        {kCookie, "Masks the proxy's effect with the alpha of its texture."},
        {kCookieInvert, "Uses the inverse of the cookie mask."},
        {"controlScale", "Multiplies every control value the proxy adds."},
    });
    return d;
}

ParamSet makeNoise() {
    const std::string g = "NoiseFX";
    ParamSet d({
        boolParam("enabled", "Enabled", false, g),
        enumParam("space", "Space", {"uv", "object", "world"}, "object", g),
        number("scale", "Scale", 1.0, 0.0, 1000.0, 0.0, 10.0, g),
        number("intensity", "Intensity", 1.0, -10.0, 10.0, 0.0, 2.0, g),
        number("shift", "Shift", 0.0, -10.0, 10.0, -1.0, 1.0, g),
    });
    d.describe({
        {"enabled", "Adds procedural noise to this control channel, on top of what is painted."},
        {"space",
         "Where the noise lives: object (moves with the object, no seams; the default), world (fixed in "
         "the scene), or uv (follows the texture layout and can show its seams)."},
        {"scale", "Size of the noise pattern: larger values give finer, busier noise."},
        {"intensity", "How strong the noise is; negative flips it."},
        {"shift", "Adds a constant to the channel: the effect moves up or down over the whole object."},
    });
    return d;
}

bool validTexture(const TextureRef& t, const Scene& scene) {
    return t.texture >= 0 && static_cast<size_t>(t.texture) < scene.textures.size();
}

} // namespace

const ParamSet& painterlyParams() {
    static const ParamSet s = makePainterly();
    return s;
}

const ParamSet& proxyParams() {
    static const ParamSet s = makeProxy();
    return s;
}

const ParamSet& materialParams(MaterialKind kind) {
    return kind == MaterialKind::Proxy ? proxyParams() : painterlyParams();
}

const ParamSet& noiseParams() {
    static const ParamSet s = makeNoise();
    return s;
}

const char* noiseSpaceName(NoiseSpace s) {
    switch (s) {
    case NoiseSpace::UV:
        return "uv";
    case NoiseSpace::Object:
        return "object";
    case NoiseSpace::World:
        return "world";
    }
    return "uv";
}

bool parseNoiseSpace(const std::string& name, NoiseSpace& out) {
    for (NoiseSpace s : {NoiseSpace::UV, NoiseSpace::Object, NoiseSpace::World})
        if (name == noiseSpaceName(s)) {
            out = s;
            return true;
        }
    return false;
}

const char* materialKindName(MaterialKind k) {
    return k == MaterialKind::Proxy ? "proxy" : "painterly";
}

bool parseMaterialKind(const std::string& name, MaterialKind& out) {
    if (name == "painterly")
        out = MaterialKind::Painterly;
    else if (name == "proxy")
        out = MaterialKind::Proxy;
    else
        return false;
    return true;
}

std::vector<std::string> materialDefines(const Material& m, const Scene& scene) {
    std::vector<std::string> d;
    const ParamValues& v = m.painterly;
    if (m.kind == MaterialKind::Proxy) {
        const ParamSet& p = proxyParams();
        d.push_back("MATERIAL_PROXY");
        if (paramBool(v, *p.find(proxy::kCookie)) && validTexture(m.cookieTexture, scene))
            d.push_back("USE_COOKIE");
    } else {
        const ParamSet& p = painterlyParams();
        d.push_back("MATERIAL_PAINTERLY");
        const std::string refl = paramEnum(v, *p.find(painterly::kReflectanceModel));
        if (refl == "halfLambert")
            d.push_back("REFLECTANCE_HALF_LAMBERT");
        else if (refl == "extendedLambert")
            d.push_back("REFLECTANCE_EXTENDED_LAMBERT");
        else if (refl == "angularLambert")
            d.push_back("REFLECTANCE_ANGULAR_LAMBERT");
        else
            d.push_back("REFLECTANCE_LAMBERT");
        const std::string spec = paramEnum(v, *p.find(painterly::kSpecularModel));
        const bool specOn = spec == "blinn" || spec == "ward";
        if (spec == "blinn") d.push_back("SPECULAR_BLINN");
        if (spec == "ward") d.push_back("SPECULAR_WARD");
        if (specOn && paramBool(v, *p.find(painterly::kSpecularMap)) &&
            validTexture(m.specularTexture, scene))
            d.push_back("USE_SPECULAR_MAP");
        if (paramBool(v, *p.find(painterly::kTransparent))) d.push_back("USE_TRANSPARENCY");
        if (paramBool(v, *p.find(painterly::kReceiveShadows))) {
            bool shadowLight = std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) {
                return l.castShadows && (l.type == LightType::Directional || l.type == LightType::Spot);
            });
            if (shadowLight) d.push_back("USE_SHADOWS");
        }
        if (paramBool(v, *p.find(painterly::kFlipBackFaces))) d.push_back("FLIP_BACK_FACES");
        if (paramBool(v, *p.find(painterly::kAlbedoTexture)) && validTexture(m.baseColorTexture, scene))
            d.push_back("USE_ALBEDO_TEXTURE");
        if (paramBool(v, *p.find(painterly::kNormalMap)) && validTexture(m.normalTexture, scene))
            d.push_back("USE_NORMAL_MAP");
        if (paramBool(v, *p.find(painterly::kAlphaMask))) d.push_back("USE_ALPHA_MASK");
        if (validTexture(m.emissiveTexture, scene)) d.push_back("USE_EMISSIVE_TEXTURE");
    }
    bool anyNoise = false;
    for (int i = 0; i < kControlChannelCount; ++i) {
        const NoiseFx& n = m.noise[static_cast<size_t>(i)];
        if (!n.enabled) continue;
        anyNoise = true;
        std::string space = noiseSpaceName(n.space);
        std::transform(space.begin(), space.end(), space.begin(),
                       [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
        d.push_back("NOISE_" + controlDefineStem(ControlChannel::fromIndex(i)) + "_" + space);
    }
    if (anyNoise) d.push_back("USE_NOISE");
    std::sort(d.begin(), d.end());
    d.erase(std::unique(d.begin(), d.end()), d.end());
    return d;
}

std::optional<std::string> validateMaterialParams(Material& material, std::vector<std::string>& warnings) {
    const ParamSet& set = materialParams(material.kind);
    ParamValues out;
    std::vector<std::string> w;
    for (const auto& [name, value] : material.painterly) {
        const ParamDecl* decl = set.find(name);
        if (!decl) {
            w.push_back("material '" + material.name + "': unknown " + materialKindName(material.kind) +
                        " attribute '" + name + "' ignored");
            continue;
        }
        ParamValue v = value;
        bool clamped = false;
        if (auto err = validateParam(*decl, v, clamped)) {
            if (decl->type == ParamType::Enum && std::holds_alternative<std::string>(v)) {
                w.push_back("material '" + material.name + "': " + *err + "; using the default");
                continue;
            }
            return "material '" + material.name + "': " + *err;
        }
        if (clamped)
            w.push_back("material '" + material.name + "': attribute '" + name +
                        "' was out of range; clamped");
        out[name] = v;
    }
    material.painterly = std::move(out);
    warnings.insert(warnings.end(), w.begin(), w.end());
    return std::nullopt;
}

void dropDefaultMaterialParams(Material& material) {
    const ParamSet& set = materialParams(material.kind);
    for (auto it = material.painterly.begin(); it != material.painterly.end();) {
        const ParamDecl* decl = set.find(it->first);
        if (decl && it->second == decl->defaultValue)
            it = material.painterly.erase(it);
        else
            ++it;
    }
}

void painterlyFromGltf(Material& material) {
    if (material.kind != MaterialKind::Painterly) return;
    if (material.alphaMode == AlphaMode::Mask) {
        material.painterly[painterly::kAlphaMask] = true;
        material.painterly[painterly::kAlphaMaskCutoff] = static_cast<double>(material.alphaCutoff);
    } else if (material.alphaMode == AlphaMode::Blend) {
        material.painterly[painterly::kTransparent] = true;
    }
    if (material.doubleSided) material.painterly[painterly::kFlipBackFaces] = true;
    dropDefaultMaterialParams(material);
}

} // namespace easel
