#include "io/gltf/easel_extension.h"

#include "style/material_decl.h"
#include "style/param_json.h"
#include "style/style.h"

#include <cfloat>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace easel {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& ptr, const std::string& problem) {
    throw std::runtime_error(ptr + ": " + problem);
}

const json& member(const json& obj, const char* key, const std::string& ptr) {
    if (!obj.contains(key)) bad(ptr + "/" + key, "missing");
    return obj[key];
}

double number(const json& j, const std::string& ptr) {
    if (!j.is_number()) bad(ptr, "expected a number");
    const double x = j.get<double>();
    if (!std::isfinite(x)) bad(ptr, "not a finite number");
    return x;
}
// A 32-bit float: values beyond its range are refused (the conversion would be undefined behaviour).
float numberF(const json& j, const std::string& ptr) {
    const double x = number(j, ptr);
    if (std::fabs(x) > FLT_MAX) bad(ptr, j.dump() + " is out of range for a 32-bit float");
    return static_cast<float>(x);
}
// A whole number in [lo, hi], checked before the conversion to int.
int wholeNumber(const json& j, const std::string& ptr, double lo, double hi, const char* what) {
    const double x = number(j, ptr);
    if (x != std::floor(x) || x < lo || x > hi)
        bad(ptr, j.dump() + " is not " + what + " (a whole number from " +
                     std::to_string(static_cast<long long>(lo)) + " to " +
                     std::to_string(static_cast<long long>(hi)) + ")");
    return static_cast<int>(x);
}

// Timeline frames: far inside int, so that frame arithmetic (last - first + 1) cannot overflow.
constexpr double kMaxFrame = 10'000'000.0;
constexpr double kMaxFps = 1000.0;

bool boolean(const json& j, const std::string& ptr) {
    if (!j.is_boolean()) bad(ptr, "expected a boolean");
    return j.get<bool>();
}

std::string string(const json& j, const std::string& ptr) {
    if (!j.is_string()) bad(ptr, "expected a string");
    return j.get<std::string>();
}

void requireObject(const json& j, const std::string& ptr) {
    if (!j.is_object()) bad(ptr, "expected an object");
}

// NoiseFX per control channel: {"<map>.<channel>": {enabled, space, scale, intensity, shift}} (materials
// and the stylization's scene-wide controls share the format).
void readNoiseChannels(const json& noise, const std::string& ptr, std::array<NoiseFx, 12>& out) {
    requireObject(noise, ptr);
    for (auto it = noise.begin(); it != noise.end(); ++it) {
        const std::string np = ptr + "/" + it.key();
        auto channel = parseControlChannel(it.key());
        if (!channel) bad(np, "unknown control channel");
        requireObject(*it, np);
        NoiseFx& fx = out[static_cast<size_t>(channel->index())];
        const json& n = *it;
        if (n.contains("enabled")) fx.enabled = boolean(n["enabled"], np + "/enabled");
        if (n.contains("space")) {
            const std::string sp = string(n["space"], np + "/space");
            if (!parseNoiseSpace(sp, fx.space))
                bad(np + "/space", "unknown noise space '" + sp + "' (uv, object or world)");
        }
        if (n.contains("scale")) fx.scale = numberF(n["scale"], np + "/scale");
        if (n.contains("intensity")) fx.intensity = numberF(n["intensity"], np + "/intensity");
        if (n.contains("shift")) fx.shift = numberF(n["shift"], np + "/shift");
    }
}

Interpolation parseInterpolation(const json& j, const std::string& ptr) {
    const std::string s = string(j, ptr);
    if (s == "step") return Interpolation::Step;
    if (s == "linear") return Interpolation::Linear;
    if (s == "smooth") return Interpolation::Smooth;
    bad(ptr, "unknown interpolation '" + s + "' (step, linear or smooth)");
}

// ---- validation of declared values ----
// A declared value is read through its declaration (style/param_json.h paramFromJson, the rule presets
// and --param follow: type check, clamping and rounding with a warning, an unknown option replaced by the
// default with a warning); a wrong type is refused. An undeclared one (a style this build does not have, a
// parameter of a newer Easel) is kept as it is, with a warning, so that saving the file loses nothing.
using DeclLookup = std::function<const ParamDecl*(const std::string&)>;

ParamValue declaredValue(const json& j, const std::string& ptr, const ParamDecl* decl,
                         std::vector<std::string>* warnings) {
    if (!decl) return paramFromJson(j, ptr);
    ParamReadResult r = paramFromJson(*decl, j);
    if (r.error) bad(ptr, "parameter '" + decl->name + "': " + *r.error);
    if (r.warning && warnings) warnings->push_back(ptr + ": parameter '" + decl->name + "': " + *r.warning);
    return r.value;
}

// `owner` names the declarations in the warning for an undeclared name ("style 'watercolor'"); empty =
// no such warning (the caller warned once already).
ParamValues readParams(const json& j, const std::string& ptr, const DeclLookup& lookup,
                       const std::string& owner, std::vector<std::string>* warnings) {
    requireObject(j, ptr);
    ParamValues out;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string p = ptr + "/" + it.key();
        const ParamDecl* decl = lookup(it.key());
        if (!decl && warnings && !owner.empty())
            warnings->push_back(p + ": " + owner + " declares no parameter '" + it.key() +
                                "'; kept unchecked");
        out[it.key()] = declaredValue(it.value(), p, decl, warnings);
    }
    return out;
}

DeclLookup materialLookup(MaterialKind kind) {
    return [kind](const std::string& name) { return materialParams(kind).find(name); };
}

// Framework parameters are declared whatever the style; a style this build lacks declares nothing else.
DeclLookup styleLookup(const StyleDecl* style) {
    return [style](const std::string& name) {
        return style ? findParam(*style, name) : frameworkDecl().params.find(name);
    };
}

json writeParams(const ParamValues& values) {
    json j = json::object();
    for (const auto& [k, v] : values) j[k] = paramToJson(v);
    return j;
}

json writeTextureRef(const TextureRef& r) {
    json j = {{"index", r.texture}};
    if (r.texCoord) j["texCoord"] = r.texCoord;
    if (r.hasTransform) {
        j["offset"] = {r.offset.x, r.offset.y};
        j["scale"] = {r.scale.x, r.scale.y};
        j["rotation"] = r.rotation;
    }
    if (r.strength != 1.0f) j["strength"] = r.strength;
    return j;
}

TextureRef readTextureRef(const json& j, const std::string& ptr, size_t textureCount) {
    requireObject(j, ptr);
    TextureRef r;
    const json& index = member(j, "index", ptr);
    if (!index.is_number_integer() || index.get<long long>() < 0 ||
        static_cast<size_t>(index.get<long long>()) >= textureCount)
        bad(ptr + "/index",
            "texture " + index.dump() + " does not exist (" + std::to_string(textureCount) + " textures)");
    r.texture = index.get<int>();
    if (j.contains("texCoord"))
        r.texCoord =
            wholeNumber(j["texCoord"], ptr + "/texCoord", 0, 2147483647.0, "a texture coordinate set");
    if (j.contains("offset") || j.contains("scale") || j.contains("rotation")) {
        r.hasTransform = true;
        auto vec2 = [&](const char* key, glm::vec2 def) {
            if (!j.contains(key)) return def;
            const json& a = j[key];
            if (!a.is_array() || a.size() != 2) bad(ptr + "/" + key, "expected two numbers");
            return glm::vec2(numberF(a[0], ptr + "/" + key + "/0"), numberF(a[1], ptr + "/" + key + "/1"));
        };
        r.offset = vec2("offset", glm::vec2(0.0f));
        r.scale = vec2("scale", glm::vec2(1.0f));
        if (j.contains("rotation")) r.rotation = numberF(j["rotation"], ptr + "/rotation");
    }
    if (j.contains("strength")) r.strength = numberF(j["strength"], ptr + "/strength");
    return r;
}

} // namespace

const char* interpolationKeyword(Interpolation i) {
    switch (i) {
    case Interpolation::Step:
        return "step";
    case Interpolation::Linear:
        return "linear";
    case Interpolation::Smooth:
        return "smooth";
    }
    return "linear";
}

json paramToJson(const ParamValue& v) {
    if (auto d = std::get_if<double>(&v)) return *d;
    if (auto b = std::get_if<bool>(&v)) return *b;
    if (auto c = std::get_if<glm::vec3>(&v)) return json::array({c->x, c->y, c->z});
    return std::get<std::string>(v);
}

ParamValue paramFromJson(const json& j, const std::string& ptr) {
    if (j.is_boolean()) return j.get<bool>();
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) return j.get<std::string>();
    if (j.is_array() && j.size() == 3 && j[0].is_number() && j[1].is_number() && j[2].is_number())
        return glm::vec3(numberF(j[0], ptr + "/0"), numberF(j[1], ptr + "/1"), numberF(j[2], ptr + "/2"));
    bad(ptr, "expected a number, boolean, string or colour [r, g, b]");
}

PrimitiveKeyData readPrimitiveExtension(const json& ext, const std::string& ptr) {
    requireObject(ext, ptr);
    PrimitiveKeyData data;
    if (!ext.contains("keys")) return data;
    const json& keys = ext["keys"];
    requireObject(keys, ptr + "/keys");
    for (auto it = keys.begin(); it != keys.end(); ++it) {
        const std::string mp = ptr + "/keys/" + it.key();
        auto map = parseControlMap(it.key());
        if (!map) bad(mp, "unknown control map (pigment, substrate, edge or abstraction)");
        if (!it->is_array()) bad(mp, "expected an array of keys");
        for (size_t i = 0; i < it->size(); ++i) {
            const json& k = (*it)[i];
            const std::string kp = mp + "/" + std::to_string(i);
            requireObject(k, kp);
            PrimitiveKeyRecord r;
            r.map = *map;
            r.indexInMap = i;
            r.time = number(member(k, "time", kp), kp + "/time");
            if (k.contains("interpolation"))
                r.interpolation = parseInterpolation(k["interpolation"], kp + "/interpolation");
            const bool hasV = k.contains("vertices"), hasVal = k.contains("values");
            if (hasV != hasVal)
                bad(kp, "needs both 'vertices' and 'values' accessors, or neither (an all-zero key)");
            if (hasV) {
                auto accessor = [&](const char* key) {
                    const json& a = k[key];
                    if (!a.is_number_integer() || a.get<long long>() < 0 || a.get<long long>() > 2147483647)
                        bad(kp + "/" + key, "expected an accessor index, found " + a.dump());
                    return a.get<int>();
                };
                r.verticesAccessor = accessor("vertices");
                r.valuesAccessor = accessor("values");
            }
            data.keys.push_back(r);
        }
    }
    return data;
}

json writePrimitiveExtension(const std::vector<PrimitiveKeyRecord>& keys) {
    json byMap = json::object();
    for (const auto& r : keys) {
        json k = {{"time", r.time}, {"interpolation", interpolationKeyword(r.interpolation)}};
        if (r.verticesAccessor >= 0) {
            k["vertices"] = r.verticesAccessor;
            k["values"] = r.valuesAccessor;
        }
        byMap[std::string(controlMapName(r.map))].push_back(k);
    }
    return json{{"keys", byMap}};
}

void readMaterialExtension(const json& ext, const std::string& ptr, size_t textureCount, Material& m,
                           std::vector<std::string>* warnings) {
    requireObject(ext, ptr);
    if (ext.contains("kind")) {
        const std::string kind = string(ext["kind"], ptr + "/kind");
        if (kind == "painterly")
            m.kind = MaterialKind::Painterly;
        else if (kind == "proxy")
            m.kind = MaterialKind::Proxy;
        else
            bad(ptr + "/kind", "unknown material kind '" + kind + "' (painterly or proxy)");
    }
    if (ext.contains("params"))
        m.painterly = readParams(ext["params"], ptr + "/params", materialLookup(m.kind),
                                 std::string("a ") + materialKindName(m.kind) + " material", warnings);
    if (ext.contains("noise")) readNoiseChannels(ext["noise"], ptr + "/noise", m.noise);
    if (ext.contains("specularTexture"))
        m.specularTexture = readTextureRef(ext["specularTexture"], ptr + "/specularTexture", textureCount);
    if (ext.contains("cookieTexture"))
        m.cookieTexture = readTextureRef(ext["cookieTexture"], ptr + "/cookieTexture", textureCount);
}

json writeMaterialExtension(const Material& m) {
    json j = {{"kind", m.kind == MaterialKind::Proxy ? "proxy" : "painterly"}};
    if (!m.painterly.empty()) j["params"] = writeParams(m.painterly);
    json noise = json::object();
    const NoiseFx def;
    for (int c = 0; c < kControlChannelCount; ++c) {
        const NoiseFx& fx = m.noise[static_cast<size_t>(c)];
        if (fx == def) continue;
        noise[std::string(controlChannelName(ControlChannel::fromIndex(c)))] = {
            {"enabled", fx.enabled},
            {"space", noiseSpaceName(fx.space)},
            {"scale", fx.scale},
            {"intensity", fx.intensity},
            {"shift", fx.shift}};
    }
    if (!noise.empty()) j["noise"] = noise;
    if (m.specularTexture.texture >= 0) j["specularTexture"] = writeTextureRef(m.specularTexture);
    if (m.cookieTexture.texture >= 0) j["cookieTexture"] = writeTextureRef(m.cookieTexture);
    return j;
}

void readNodeExtension(const json& ext, const std::string& ptr, Node& n) {
    requireObject(ext, ptr);
    if (ext.contains("visible")) n.visible = boolean(ext["visible"], ptr + "/visible");
}

json writeNodeExtension(const Node& n) {
    if (n.visible) return nullptr;
    return json{{"visible", false}};
}

// The stylization's scene-wide controls (since version 2): {"offsets": {"<map>.<channel>": number},
// "noise": {"<map>.<channel>": {enabled, space, scale, intensity, shift}}}.
void readSceneControls(const json& c, const std::string& ptr, Stylization::Controls& out) {
    requireObject(c, ptr);
    if (c.contains("offsets")) {
        const json& o = c["offsets"];
        requireObject(o, ptr + "/offsets");
        for (auto it = o.begin(); it != o.end(); ++it) {
            const std::string op = ptr + "/offsets/" + it.key();
            auto channel = parseControlChannel(it.key());
            if (!channel) bad(op, "unknown control channel");
            out.offset[static_cast<size_t>(channel->index())] = numberF(*it, op);
        }
    }
    if (c.contains("noise")) readNoiseChannels(c["noise"], ptr + "/noise", out.noise);
}

json writeSceneControls(const Stylization::Controls& c) {
    json offsets = json::object(), noise = json::object();
    for (int i = 0; i < kControlChannelCount; ++i) {
        const std::string name(controlChannelName(ControlChannel::fromIndex(i)));
        const auto k = static_cast<size_t>(i);
        if (c.offset[k] != 0.0f) offsets[name] = c.offset[k];
        const NoiseFx& fx = c.noise[k];
        if (fx != NoiseFx{})
            noise[name] = {{"enabled", fx.enabled},
                           {"space", noiseSpaceName(fx.space)},
                           {"scale", fx.scale},
                           {"intensity", fx.intensity},
                           {"shift", fx.shift}};
    }
    json j = json::object();
    if (!offsets.empty()) j["offsets"] = offsets;
    if (!noise.empty()) j["noise"] = noise;
    return j;
}

namespace {
// The declaration a parameter track animates; refuses a target that does not exist ("material:99").
const ParamDecl* trackDecl(const std::string& target, const std::string& param, const std::string& tp,
                           Scene& s, const StyleDecl* style) {
    if (target == "style") {
        const ParamDecl* d = styleLookup(style)(param);
        if (!d && style)
            s.warnings.push_back(tp + "/param: style '" + style->name + "' declares no parameter '" + param +
                                 "'; the track is kept unchecked");
        return d;
    }
    const std::string prefix = "material:";
    const std::string digits = target.rfind(prefix, 0) == 0 ? target.substr(prefix.size()) : std::string();
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
        bad(tp + "/target", "unknown target '" + target + "' (style or material:<index>)");
    const size_t index = std::stoul(digits);
    if (index >= s.materials.size())
        bad(tp + "/target",
            "material " + digits + " does not exist (" + std::to_string(s.materials.size()) + " materials)");
    const Material& m = s.materials[index];
    const ParamDecl* d = materialParams(m.kind).find(param);
    if (!d)
        s.warnings.push_back(tp + "/param: a " + std::string(materialKindName(m.kind)) +
                             " material declares no parameter '" + param + "'; the track is kept unchecked");
    return d;
}
} // namespace

void readSceneExtension(const json& ext, const std::string& ptr, Scene& s) {
    requireObject(ext, ptr);
    if (ext.contains("version")) {
        double v = number(ext["version"], ptr + "/version");
        if (v > kEaselExtensionVersion)
            bad(ptr + "/version", "written by a newer Easel (format version " + ext["version"].dump() +
                                      ", this build reads up to " + std::to_string(kEaselExtensionVersion) +
                                      ")");
    }
    if (ext.contains("style")) s.stylization.style = string(ext["style"], ptr + "/style");
    const StyleDecl* style = findStyle(s.stylization.style);
    if (!style)
        s.warnings.push_back(ptr + "/style: style '" + s.stylization.style +
                             "' is not known to this build; its parameters are kept unchecked");
    const std::string styleOwner = style ? "style '" + style->name + "'" : std::string();
    if (ext.contains("params"))
        s.stylization.params =
            readParams(ext["params"], ptr + "/params", styleLookup(style), styleOwner, &s.warnings);
    if (ext.contains("controls"))
        readSceneControls(ext["controls"], ptr + "/controls", s.stylization.controls);
    if (ext.contains("timeline")) {
        const json& t = ext["timeline"];
        const std::string tp = ptr + "/timeline";
        requireObject(t, tp);
        s.timeline.fromFile = true;
        if (t.contains("fps")) s.timeline.fps = number(t["fps"], tp + "/fps");
        if (t.contains("firstFrame"))
            s.timeline.firstFrame =
                wholeNumber(t["firstFrame"], tp + "/firstFrame", -kMaxFrame, kMaxFrame, "a frame number");
        if (t.contains("lastFrame"))
            s.timeline.lastFrame =
                wholeNumber(t["lastFrame"], tp + "/lastFrame", -kMaxFrame, kMaxFrame, "a frame number");
        if (t.contains("time")) s.timeline.time = number(t["time"], tp + "/time");
        if (!(s.timeline.fps > 0.0) || s.timeline.fps > kMaxFps)
            bad(tp + "/fps", "must be positive and at most " + std::to_string(static_cast<int>(kMaxFps)));
    }
    if (ext.contains("paramTracks")) {
        const json& tracks = ext["paramTracks"];
        if (!tracks.is_array()) bad(ptr + "/paramTracks", "expected an array");
        for (size_t i = 0; i < tracks.size(); ++i) {
            const std::string tp = ptr + "/paramTracks/" + std::to_string(i);
            const json& t = tracks[i];
            requireObject(t, tp);
            ParamTrack track;
            track.target = string(member(t, "target", tp), tp + "/target");
            track.param = string(member(t, "param", tp), tp + "/param");
            const ParamDecl* decl = trackDecl(track.target, track.param, tp, s, style);
            const json& keys = member(t, "keys", tp);
            if (!keys.is_array()) bad(tp + "/keys", "expected an array");
            for (size_t k = 0; k < keys.size(); ++k) {
                const std::string kp = tp + "/keys/" + std::to_string(k);
                requireObject(keys[k], kp);
                ParamKey key;
                key.time = number(member(keys[k], "time", kp), kp + "/time");
                key.value = declaredValue(member(keys[k], "value", kp), kp + "/value", decl, &s.warnings);
                if (keys[k].contains("interpolation"))
                    key.interpolation = parseInterpolation(keys[k]["interpolation"], kp + "/interpolation");
                track.keys.push_back(std::move(key));
            }
            s.paramTracks.push_back(std::move(track));
        }
    }
    // An orbit view (the editor's, a bookmark's).
    const auto orbitView = [&](const json& v, const std::string& vp) {
        requireObject(v, vp);
        OrbitCamera c;
        const json& t = member(v, "target", vp);
        if (!t.is_array() || t.size() != 3) bad(vp + "/target", "expected [x, y, z]");
        for (int i = 0; i < 3; ++i) c.target[i] = numberF(t[static_cast<size_t>(i)], vp + "/target");
        c.distance = numberF(member(v, "distance", vp), vp + "/distance");
        if (!(c.distance > 0.0f)) bad(vp + "/distance", "must be positive");
        c.yaw = numberF(member(v, "yaw", vp), vp + "/yaw");
        c.pitch = numberF(member(v, "pitch", vp), vp + "/pitch");
        if (std::fabs(c.pitch) > 1.5708f) bad(vp + "/pitch", "must be within +-pi/2 radians");
        c.yfov = numberF(member(v, "yfov", vp), vp + "/yfov");
        if (!(c.yfov > 0.0f && c.yfov < 3.1f)) bad(vp + "/yfov", "must be between 0 and pi radians");
        if (v.contains("orthographic")) c.orthographic = boolean(v["orthographic"], vp + "/orthographic");
        return c;
    };
    if (ext.contains("editorView")) {
        // A view that does not read is dropped with a warning: the scene itself is fine.
        try {
            s.editorView = orbitView(ext["editorView"], ptr + "/editorView");
        } catch (const std::exception& e) {
            s.warnings.push_back(std::string(e.what()) + " (the editor frames the scene instead)");
        }
    }
    if (ext.contains("viewBookmarks")) {
        // So is a bookmark that does not read; the others stay.
        const json& marks = ext["viewBookmarks"];
        const std::string bp = ptr + "/viewBookmarks";
        if (!marks.is_array()) {
            s.warnings.push_back(bp + ": expected an array of bookmarks (the bookmarks are dropped)");
        } else {
            for (size_t i = 0; i < marks.size(); ++i) {
                const std::string mp = bp + "/" + std::to_string(i);
                try {
                    requireObject(marks[i], mp);
                    const json& name = member(marks[i], "name", mp);
                    if (!name.is_string()) bad(mp + "/name", "expected a string");
                    s.viewBookmarks.push_back(
                        {name.get<std::string>(), orbitView(member(marks[i], "view", mp), mp + "/view")});
                } catch (const std::exception& e) {
                    s.warnings.push_back(std::string(e.what()) + " (that bookmark is dropped)");
                }
            }
        }
    }
    if (ext.contains("lightShadows")) {
        const json& l = ext["lightShadows"];
        if (!l.is_array()) bad(ptr + "/lightShadows", "expected an array of booleans");
        for (size_t i = 0; i < l.size() && i < s.lights.size(); ++i)
            s.lights[i].castShadows = boolean(l[i], ptr + "/lightShadows/" + std::to_string(i));
    }
}

json writeSceneExtension(const Scene& s) {
    json j = {{"version", kEaselExtensionVersion}, {"style", s.stylization.style}};
    if (!s.stylization.params.empty()) j["params"] = writeParams(s.stylization.params);
    if (!s.stylization.controls.empty()) j["controls"] = writeSceneControls(s.stylization.controls);
    j["timeline"] = {{"fps", s.timeline.fps},
                     {"firstFrame", s.timeline.firstFrame},
                     {"lastFrame", s.timeline.lastFrame},
                     {"time", s.timeline.time}};
    if (!s.paramTracks.empty()) {
        json tracks = json::array();
        for (const auto& t : s.paramTracks) {
            json keys = json::array();
            for (const auto& k : t.keys)
                keys.push_back({{"time", k.time},
                                {"value", paramToJson(k.value)},
                                {"interpolation", interpolationKeyword(k.interpolation)}});
            tracks.push_back({{"target", t.target}, {"param", t.param}, {"keys", keys}});
        }
        j["paramTracks"] = tracks;
    }
    const auto orbitJson = [](const OrbitCamera& c) {
        return json{{"target", {c.target.x, c.target.y, c.target.z}},
                    {"distance", c.distance},
                    {"yaw", c.yaw},
                    {"pitch", c.pitch},
                    {"yfov", c.yfov},
                    {"orthographic", c.orthographic}};
    };
    if (s.editorView) j["editorView"] = orbitJson(*s.editorView);
    if (!s.viewBookmarks.empty()) {
        json marks = json::array();
        for (const auto& b : s.viewBookmarks)
            marks.push_back({{"name", b.name}, {"view", orbitJson(b.camera)}});
        j["viewBookmarks"] = marks;
    }
    bool anyNoShadow = false;
    for (const auto& l : s.lights) anyNoShadow |= !l.castShadows;
    if (anyNoShadow) {
        json shadows = json::array();
        for (const auto& l : s.lights) shadows.push_back(l.castShadows);
        j["lightShadows"] = shadows;
    }
    return j;
}

} // namespace easel
