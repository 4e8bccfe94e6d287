#define TINYGLTF_IMPLEMENTATION
#include "io/gltf/gltf_import.h"

#include "io/files.h"
#include "io/gltf/easel_extension.h"
#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_animation.h"
#include "io/gltf/gltf_container.h"
#include "io/gltf/gltf_draco.h"
#include "io/gltf/gltf_extensions.h"
#include "io/gltf/gltf_folder.h"
#include "io/gltf/gltf_schema.h"
#include "io/gltf/gltf_skin.h"
#include "io/gltf/tinygltf_config.h"
#include "io/image.h"
#include "io/mesh/primitive_builder.h"
#include "scene/deform.h"
#include "scene/message.h"
#include "style/material_decl.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

namespace easel {

bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    image->width = image->height = image->component = -1;
    return true;
}

namespace {

using nlohmann::json;

using namespace gltfread; // fail, AccessorReader, indexed, componentName: io/gltf_accessor.h

const char* modeName(int mode) {
    switch (mode) {
    case 0:
        return "points";
    case 1:
        return "lines";
    case 2:
        return "line loop";
    case 3:
        return "line strip";
    default:
        return "unknown mode";
    }
}

// Deepest node hierarchy accepted (the editor's outliner and other tree walks stay far from any limit).
constexpr size_t kMaxNodeDepth = 1024;

class GltfImporter {
  public:
    GltfImporter(const tinygltf::Model& model, const json& doc)
        : model_(model), doc_(doc), reader_(model), keeper_(model.textures.size(), scene_.warnings) {}

    Scene run() {
        readTextures();
        readMaterials();
        readMeshes();
        readCameras();
        readLights();
        readNodes();
        readRoots();
        readSkins(model_, reader_, scene_);
        keepSkinExtensions();
        readRootExtension();
        warnUnsupported();
        return std::move(scene_);
    }

  private:
    const json& arrayOf(const char* key) const {
        static const json empty = json::array();
        auto it = doc_.find(key);
        return it == doc_.end() ? empty : *it;
    }

    // Extensions Easel neither reads nor keeps (those on objects a save rewrites) get a warning; the
    // ones it keeps (io/gltf/gltf_extensions.h) do not, and stay required when the file required them.
    void warnUnsupported() {
        gltfext::warnDropped(doc_, keeper_.names(),
                             {"KHR_texture_transform", "KHR_lights_punctual",
                              "KHR_materials_emissive_strength", kDracoExtension, kEaselExtension},
                             scene_.warnings);
        for (const auto& e : arrayOf("extensionsRequired"))
            if (keeper_.names().count(e.get<std::string>()))
                scene_.extensionsRequired.push_back(e.get<std::string>());
        if (model_.scenes.size() > 1)
            scene_.warnings.push_back("the file has " + std::to_string(model_.scenes.size()) +
                                      " scenes; scene " + std::to_string(sceneIndex_) + " was loaded");
    }

    TextureRef textureRef(const json& parent, const char* key, const std::string& ptr) {
        TextureRef r;
        auto it = parent.find(key);
        if (it == parent.end()) return r;
        const std::string p = ptr + "/" + key;
        if (!it->contains("index")) fail(p + "/index: missing");
        r.texture = (*it)["index"].get<int>();
        checkIndex(r.texture, scene_.textures.size(), p + "/index", "texture");
        r.texCoord = it->value("texCoord", 0);
        r.strength = it->value("scale", it->value("strength", 1.0f));
        auto ext = it->find("extensions");
        if (ext != it->end() && ext->contains("KHR_texture_transform")) {
            const json& t = (*ext)["KHR_texture_transform"];
            r.hasTransform = true;
            if (t.contains("offset")) r.offset = {t["offset"][0].get<float>(), t["offset"][1].get<float>()};
            if (t.contains("scale")) r.scale = {t["scale"][0].get<float>(), t["scale"][1].get<float>()};
            r.rotation = t.value("rotation", 0.0f);
            if (t.contains("texCoord")) r.texCoord = t["texCoord"].get<int>();
        }
        r.extensions = keeper_.keep(*it, p, {"KHR_texture_transform"});
        return r;
    }

    void readTextures() {
        const json& textures = arrayOf("textures");
        for (size_t i = 0; i < model_.textures.size(); ++i) {
            const auto& t = model_.textures[i];
            Texture tex;
            tex.name = t.name;
            tex.sampler = t.sampler;
            if (t.sampler >= 0) {
                checkIndex(t.sampler, model_.samplers.size(), indexed("textures", i) + "/sampler", "sampler");
                const auto& s = model_.samplers[static_cast<size_t>(t.sampler)];
                tex.magFilter = s.magFilter;
                tex.minFilter = s.minFilter;
                tex.wrapS = s.wrapS;
                tex.wrapT = s.wrapT;
            }
            int source = t.source;
            if (source < 0 && i < textures.size()) source = textures[i].value("source", -1);
            if (source >= 0) {
                checkIndex(source, model_.images.size(), indexed("textures", i) + "/source", "image");
                const auto& img = model_.images[static_cast<size_t>(source)];
                if (tex.name.empty()) tex.name = img.name;
                if (img.uri.rfind("data:", 0) != 0) tex.uri = img.uri;
                tex.mimeType = img.mimeType;
                tex.encoded = img.image;
                if (tex.mimeType.empty() && tex.encoded.size() > 3)
                    tex.mimeType =
                        tex.encoded[0] == 0x89 && tex.encoded[1] == 'P' ? "image/png" : "image/jpeg";
                decode(tex, indexed("images", static_cast<size_t>(source)));
            }
            if (i < textures.size()) tex.extensions = keeper_.keep(textures[i], indexed("textures", i));
            scene_.textures.push_back(std::move(tex));
        }
    }

    void decode(Texture& tex, const std::string& ptr) {
        if (tex.encoded.empty()) {
            scene_.warnings.push_back(ptr + ": image '" + tex.uri +
                                      "' could not be loaded; the texture is empty");
            return;
        }
        try {
            decodeTexture(tex, ptr + (tex.uri.empty() ? "" : " (" + tex.uri + ")"));
        } catch (const std::exception& e) {
            scene_.warnings.push_back(std::string(e.what()) + "; the texture is kept undecoded");
        }
    }

    void readMaterials() {
        const json& materials = arrayOf("materials");
        for (size_t i = 0; i < materials.size(); ++i) {
            const json& m = materials[i];
            const std::string ptr = indexed("materials", i);
            Material mat;
            mat.name = m.value("name", "");
            if (auto pbr = m.find("pbrMetallicRoughness"); pbr != m.end()) {
                if (pbr->contains("baseColorFactor")) {
                    const json& f = (*pbr)["baseColorFactor"];
                    mat.baseColorFactor = {f[0].get<float>(), f[1].get<float>(), f[2].get<float>(),
                                           f[3].get<float>()};
                }
                mat.baseColorTexture = textureRef(*pbr, "baseColorTexture", ptr + "/pbrMetallicRoughness");
                mat.metallicFactor = pbr->value("metallicFactor", 1.0f);
                mat.roughnessFactor = pbr->value("roughnessFactor", 1.0f);
                mat.metallicRoughnessTexture =
                    textureRef(*pbr, "metallicRoughnessTexture", ptr + "/pbrMetallicRoughness");
            }
            mat.normalTexture = textureRef(m, "normalTexture", ptr);
            mat.occlusionTexture = textureRef(m, "occlusionTexture", ptr);
            mat.emissiveTexture = textureRef(m, "emissiveTexture", ptr);
            if (m.contains("emissiveFactor")) {
                const json& f = m["emissiveFactor"];
                mat.emissiveFactor = {f[0].get<float>(), f[1].get<float>(), f[2].get<float>()};
            }
            if (auto ext = m.find("extensions");
                ext != m.end() && ext->contains("KHR_materials_emissive_strength"))
                mat.emissiveStrength =
                    (*ext)["KHR_materials_emissive_strength"].value("emissiveStrength", 1.0f);
            const std::string alpha = m.value("alphaMode", "OPAQUE");
            if (alpha == "OPAQUE")
                mat.alphaMode = AlphaMode::Opaque;
            else if (alpha == "MASK")
                mat.alphaMode = AlphaMode::Mask;
            else if (alpha == "BLEND")
                mat.alphaMode = AlphaMode::Blend;
            else
                fail(ptr + "/alphaMode: unknown alpha mode '" + alpha + "'");
            mat.alphaCutoff = m.value("alphaCutoff", 0.5f);
            mat.doubleSided = m.value("doubleSided", false);
            if (auto ext = m.find("extensions"); ext != m.end() && ext->contains(kEaselExtension))
                readMaterialExtension((*ext)[kEaselExtension], ptr + "/extensions/" + kEaselExtension,
                                      scene_.textures.size(), mat, &scene_.warnings);
            else
                painterlyFromGltf(mat); // a plain glTF PBR material becomes a painterly one (alpha, sides)
            mat.extensions = keeper_.keep(m, ptr, {"KHR_materials_emissive_strength", kEaselExtension});
            scene_.materials.push_back(std::move(mat));
        }
    }

    std::vector<std::array<uint32_t, 3>> assemble(int mode, const std::vector<uint32_t>& idx,
                                                  size_t vertexCount, const std::string& what) {
        for (size_t i = 0; i < idx.size(); ++i)
            if (idx[i] >= vertexCount)
                fail(what + ": index " + std::to_string(idx[i]) + " at position " + std::to_string(i) +
                     " is out of range (" + std::to_string(vertexCount) + " vertices)");
        std::vector<std::array<uint32_t, 3>> tris;
        const size_t n = idx.size();
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (n % 3)
                scene_.warnings.push_back(what + ": " + std::to_string(n % 3) +
                                          " trailing indices ignored (not a multiple of 3)");
            tris.reserve(n / 3);
            for (size_t i = 0; i + 2 < n; i += 3) tris.push_back({idx[i], idx[i + 1], idx[i + 2]});
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (size_t i = 0; i + 2 < n; ++i)
                tris.push_back(i % 2 == 0 ? std::array<uint32_t, 3>{idx[i], idx[i + 1], idx[i + 2]}
                                          : std::array<uint32_t, 3>{idx[i + 1], idx[i], idx[i + 2]});
        } else { // fan
            for (size_t i = 1; i + 1 < n; ++i) tris.push_back({idx[i], idx[i + 1], idx[0]});
        }
        return tris;
    }

    void readMeshes() {
        const std::vector<int> floatOnly = {TINYGLTF_COMPONENT_TYPE_FLOAT};
        const std::vector<int> floatOrNorm = {TINYGLTF_COMPONENT_TYPE_FLOAT,
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
        const json& meshes = arrayOf("meshes");
        for (size_t mi = 0; mi < model_.meshes.size(); ++mi) {
            const auto& gm = model_.meshes[mi];
            Mesh mesh;
            mesh.name = gm.name;
            mesh.primitives.reserve(gm.primitives.size()); // no reallocation: it would copy the meshes
            BuildStats stats;
            int targetCount = -1; // morph targets of the mesh's primitives (all must have as many)
            for (size_t pi = 0; pi < gm.primitives.size(); ++pi) {
                const auto& gp = gm.primitives[pi];
                const std::string ptr = indexed("meshes", mi) + "/primitives/" + std::to_string(pi);
                const std::string what =
                    "mesh '" + gm.name + "' primitive " + std::to_string(pi) + " (" + ptr + ")";
                if (gp.mode < TINYGLTF_MODE_TRIANGLES || gp.mode > TINYGLTF_MODE_TRIANGLE_FAN) {
                    if (gp.mode >= 0 && gp.mode < TINYGLTF_MODE_TRIANGLES) {
                        scene_.warnings.push_back(what + ": " + modeName(gp.mode) +
                                                  " skipped (only triangles are drawn)");
                        continue;
                    }
                    fail(ptr + "/mode: unknown primitive mode " + std::to_string(gp.mode));
                }
                auto pos = gp.attributes.find("POSITION");
                if (pos == gp.attributes.end()) {
                    scene_.warnings.push_back(what + ": no POSITION attribute; skipped");
                    continue;
                }
                SourceGeometry g;
                int comps = 0;
                g.positions = toVectors<glm::vec3>(
                    reader_.floats(pos->second, {3}, floatOnly, ptr + "/attributes/POSITION", comps), 3);
                const size_t n = g.positions.size();
                auto optional = [&](const char* name, std::vector<int> counts, const std::vector<int>& types,
                                    auto& dst) {
                    auto it = gp.attributes.find(name);
                    if (it == gp.attributes.end()) return;
                    int c = 0;
                    const std::string ap = ptr + "/attributes/" + name;
                    auto flat = reader_.floats(it->second, counts, types, ap, c);
                    using V = typename std::decay_t<decltype(dst)>::value_type;
                    dst = toVectors<V>(flat, c);
                    if (c == 3 && V::length() == 4)
                        for (auto& v : dst) v[3] = 1.0f; // RGB colour: opaque
                    if (dst.size() != n)
                        fail(ap + ": accessor " + std::to_string(it->second) + " has " +
                             std::to_string(dst.size()) + " elements, POSITION has " + std::to_string(n));
                };
                optional("NORMAL", {3}, floatOnly, g.normals);
                optional("TEXCOORD_0", {2}, floatOrNorm, g.texcoords);
                optional("TEXCOORD_1", {2}, floatOrNorm, g.texcoords1);
                optional("COLOR_0", {3, 4}, floatOrNorm, g.colors);
                optional("TANGENT", {4}, floatOnly, g.tangents);
                for (int c = 0; c < kControlMapCount; ++c)
                    optional(kPaintedAttributeNames[c], {3}, floatOnly, g.painted[static_cast<size_t>(c)]);
                readDeformation(reader_, gp, ptr, n, g, scene_.warnings);
                if (targetCount >= 0 && static_cast<size_t>(targetCount) != g.targets.size())
                    fail(ptr + "/targets: " + std::to_string(g.targets.size()) +
                         " morph target(s), an earlier "
                         "primitive of the mesh has " +
                         std::to_string(targetCount) + " (glTF needs the same number)");
                targetCount = static_cast<int>(g.targets.size());

                std::vector<uint32_t> idx;
                if (gp.indices >= 0) {
                    idx = reader_.indices(gp.indices, ptr + "/indices", true);
                } else {
                    idx.resize(n);
                    for (size_t i = 0; i < n; ++i) idx[i] = static_cast<uint32_t>(i);
                }
                g.triangles = assemble(gp.mode, idx, n, ptr + "/indices");
                Primitive& prim = mesh.primitives.emplace_back();
                buildPrimitive(std::move(g), stats, prim);
                if (gp.material >= 0)
                    checkIndex(gp.material, scene_.materials.size(), ptr + "/material", "material");
                prim.material = gp.material;
                if (mi < meshes.size()) {
                    const json& jp = meshes[mi]["primitives"][pi];
                    if (auto ext = jp.find("extensions"); ext != jp.end() && ext->contains(kEaselExtension))
                        readPrimitiveKeys((*ext)[kEaselExtension], ptr + "/extensions/" + kEaselExtension,
                                          prim);
                    // Draco is decoded (gltf_draco.h) and the mesh saved uncompressed: not kept.
                    prim.extensions = keeper_.keep(jp, ptr, {kEaselExtension, kDracoExtension});
                }
            }
            mesh.weights = morphWeightList(gm.weights, indexed("meshes", mi) + "/weights",
                                           static_cast<size_t>(std::max(targetCount, 0)), "the mesh");
            if (mi < meshes.size()) mesh.extensions = keeper_.keep(meshes[mi], indexed("meshes", mi));
            if (stats.separatedTriangles)
                scene_.warnings.push_back("mesh '" + gm.name +
                                          "': " + std::to_string(stats.separatedTriangles) +
                                          " non-manifold triangle(s) kept on duplicated vertices");
            if (stats.degenerateTriangles)
                scene_.warnings.push_back("mesh '" + gm.name +
                                          "': " + std::to_string(stats.degenerateTriangles) +
                                          " degenerate triangle(s) (repeated index) kept");
            scene_.meshes.push_back(std::move(mesh));
        }
    }

    // Keys are stored per source vertex; each OpenMesh copy of a source vertex gets the same value.
    void readPrimitiveKeys(const json& ext, const std::string& ptr, Primitive& prim) {
        PrimitiveKeyData data = readPrimitiveExtension(ext, ptr);
        std::vector<std::vector<uint32_t>> copies(prim.sourceVertexCount);
        for (size_t v = 0; v < prim.sourceVertex.size(); ++v)
            copies[prim.sourceVertex[v]].push_back(static_cast<uint32_t>(v));
        for (auto& k : data.keys) {
            const std::string kp =
                ptr + "/keys/" + controlMapName(k.map).data() + "/" + std::to_string(k.indexInMap);
            PaintKey key;
            key.time = k.time;
            key.interpolation = k.interpolation;
            std::vector<uint32_t> verts;
            std::vector<glm::vec3> vals;
            if (k.verticesAccessor >= 0) {
                verts = reader_.indices(k.verticesAccessor, kp + "/vertices", false);
                int c = 0;
                vals = toVectors<glm::vec3>(
                    reader_.floats(k.valuesAccessor, {3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, kp + "/values", c),
                    3);
                if (vals.size() != verts.size())
                    fail(kp + ": " + std::to_string(verts.size()) + " vertices but " +
                         std::to_string(vals.size()) + " values");
            }
            std::vector<std::pair<uint32_t, glm::vec3>> entries;
            for (size_t i = 0; i < verts.size(); ++i) {
                if (verts[i] >= prim.sourceVertexCount)
                    fail(kp + "/vertices: vertex " + std::to_string(verts[i]) + " is out of range (" +
                         std::to_string(prim.sourceVertexCount) + " vertices)");
                for (uint32_t v : copies[verts[i]]) entries.emplace_back(v, vals[i]);
            }
            std::sort(entries.begin(), entries.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
            for (size_t i = 1; i < entries.size(); ++i)
                if (entries[i].first == entries[i - 1].first) fail(kp + "/vertices: vertex listed twice");
            for (auto& [v, val] : entries) {
                key.vertices.push_back(v);
                key.values.push_back(val);
            }
            prim.keys.maps[static_cast<size_t>(k.map)].push_back(std::move(key));
        }
        for (auto& m : prim.keys.maps)
            std::stable_sort(m.begin(), m.end(),
                             [](const PaintKey& a, const PaintKey& b) { return a.time < b.time; });
    }

    void readCameras() {
        const json& cameras = arrayOf("cameras");
        for (size_t i = 0; i < cameras.size(); ++i) {
            const json& c = cameras[i];
            const std::string ptr = indexed("cameras", i);
            Camera cam;
            cam.name = c.value("name", "");
            const std::string type = c.value("type", "");
            if (type == "perspective") {
                if (!c.contains("perspective")) fail(ptr + "/perspective: missing");
                const json& p = c["perspective"];
                cam.yfov = p.value("yfov", cam.yfov);
                cam.aspectRatio = p.value("aspectRatio", 0.0f);
                cam.znear = p.value("znear", cam.znear);
                cam.zfar = p.value("zfar", 0.0f);
            } else if (type == "orthographic") {
                if (!c.contains("orthographic")) fail(ptr + "/orthographic: missing");
                const json& o = c["orthographic"];
                cam.orthographic = true;
                cam.xmag = o.value("xmag", 1.0f);
                cam.ymag = o.value("ymag", 1.0f);
                cam.znear = o.value("znear", cam.znear);
                cam.zfar = o.value("zfar", 0.0f);
            } else {
                fail(ptr + "/type: unknown camera type '" + type + "'");
            }
            cam.extensions = keeper_.keep(c, ptr);
            scene_.cameras.push_back(cam);
        }
    }

    void readLights() {
        auto ext = doc_.find("extensions");
        if (ext == doc_.end() || !ext->is_object() || !ext->contains("KHR_lights_punctual")) return;
        const json& k = (*ext)["KHR_lights_punctual"];
        const std::string ptr = "/extensions/KHR_lights_punctual/lights";
        if (!k.is_object() || !k.contains("lights") || !k["lights"].is_array())
            fail(ptr + ": expected an array");
        const json& lights = k["lights"];
        for (size_t i = 0; i < lights.size(); ++i) {
            const json& l = lights[i];
            const std::string lp = ptr + "/" + std::to_string(i);
            try {
                Light light;
                light.name = l.value("name", "");
                const std::string type = l.value("type", "");
                if (type == "directional")
                    light.type = LightType::Directional;
                else if (type == "point")
                    light.type = LightType::Point;
                else if (type == "spot")
                    light.type = LightType::Spot;
                else
                    fail(lp + "/type: unknown light type '" + type + "'");
                if (l.contains("color"))
                    light.color = {l["color"].at(0).get<float>(), l["color"].at(1).get<float>(),
                                   l["color"].at(2).get<float>()};
                light.intensity = l.value("intensity", 1.0f);
                light.range = l.value("range", 0.0f);
                if (l.contains("spot")) {
                    light.innerConeAngle = l["spot"].value("innerConeAngle", 0.0f);
                    light.outerConeAngle = l["spot"].value("outerConeAngle", 0.7853982f);
                }
                scene_.lights.push_back(light);
            } catch (const json::exception& e) {
                fail(lp + ": " + e.what());
            }
        }
    }

    void readNodes() {
        const json& nodes = arrayOf("nodes");
        const size_t count = nodes.size();
        std::vector<int> parent(count, -1);
        for (size_t i = 0; i < count; ++i) {
            const json& jn = nodes[i];
            const std::string ptr = indexed("nodes", i);
            Node node;
            node.name = jn.value("name", "");
            if (jn.contains("matrix")) {
                node.transform.useMatrix = true;
                for (int c = 0; c < 16; ++c)
                    node.transform.matrix[c / 4][c % 4] = jn["matrix"][static_cast<size_t>(c)].get<float>();
            }
            if (jn.contains("translation")) {
                const json& t = jn["translation"];
                node.transform.translation = {t[0].get<float>(), t[1].get<float>(), t[2].get<float>()};
            }
            if (jn.contains("rotation")) {
                const json& r = jn["rotation"];
                node.transform.rotation =
                    glm::quat(r[3].get<float>(), r[0].get<float>(), r[1].get<float>(), r[2].get<float>());
            }
            if (jn.contains("scale")) {
                const json& s = jn["scale"];
                node.transform.scale = {s[0].get<float>(), s[1].get<float>(), s[2].get<float>()};
            }
            const Transform& tr = node.transform;
            bool finite = true;
            for (int c = 0; c < 4; ++c)
                for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(tr.matrix[c][k]);
            for (int k = 0; k < 3; ++k)
                finite = finite && std::isfinite(tr.translation[k]) && std::isfinite(tr.scale[k]);
            for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(tr.rotation[k]);
            if (!finite) fail(ptr + ": transform is not finite (NaN or Inf)");
            node.mesh = jn.value("mesh", -1);
            if (node.mesh >= 0) checkIndex(node.mesh, scene_.meshes.size(), ptr + "/mesh", "mesh");
            node.camera = jn.value("camera", -1);
            if (node.camera >= 0) checkIndex(node.camera, scene_.cameras.size(), ptr + "/camera", "camera");
            node.skin = jn.value("skin", -1);
            if (i < model_.nodes.size() && !model_.nodes[i].weights.empty()) {
                if (node.mesh < 0) fail(ptr + "/weights: the node has no mesh");
                node.weights = morphWeightList(
                    model_.nodes[i].weights, ptr + "/weights",
                    morphTargetCount(scene_.meshes[static_cast<size_t>(node.mesh)]), "its mesh");
            }
            if (auto ext = jn.find("extensions"); ext != jn.end()) {
                if (auto kl = ext->find("KHR_lights_punctual"); kl != ext->end()) {
                    if (!kl->is_object() || !kl->contains("light") || !(*kl)["light"].is_number_integer())
                        fail(ptr + "/extensions/KHR_lights_punctual/light: expected a light index");
                    node.light = (*kl)["light"].get<int>();
                    checkIndex(node.light, scene_.lights.size(),
                               ptr + "/extensions/KHR_lights_punctual/light", "light");
                }
                if (auto ke = ext->find(kEaselExtension); ke != ext->end())
                    readNodeExtension(*ke, ptr + "/extensions/" + kEaselExtension, node);
                node.extensions = keeper_.keep(jn, ptr, {"KHR_lights_punctual", kEaselExtension});
            }
            for (const auto& c : jn.value("children", json::array())) {
                int child = c.get<int>();
                checkIndex(child, count, ptr + "/children", "node");
                if (static_cast<size_t>(child) == i)
                    fail(ptr + "/children: node is its own child (recursive nodes)");
                if (parent[static_cast<size_t>(child)] >= 0)
                    fail(ptr + "/children: node " + std::to_string(child) + " already has parent " +
                         std::to_string(parent[static_cast<size_t>(child)]) + " (nodes must form a tree)");
                parent[static_cast<size_t>(child)] = static_cast<int>(i);
                node.children.push_back(child);
            }
            scene_.nodes.push_back(std::move(node));
        }
        // With at most one parent each, a loop is a chain of parents that comes back to where it started.
        // Linear time (a chain of 100,000 nodes must not take 10^10 steps): each node's depth is found once,
        // walking up only to the first node whose depth is known.
        constexpr size_t kUnknown = std::numeric_limits<size_t>::max(), kOnPath = kUnknown - 1;
        std::vector<size_t> depth(count, kUnknown);
        std::vector<size_t> path;
        for (size_t i = 0; i < count; ++i) {
            if (depth[i] != kUnknown) continue;
            path.clear();
            size_t n = i;
            while (true) { // up to a root, or to a node whose depth is known
                if (depth[n] == kOnPath)
                    fail(indexed("nodes", n) + ": node loop (the node is its own ancestor; recursive nodes)");
                if (depth[n] != kUnknown) break;
                depth[n] = kOnPath;
                path.push_back(n);
                if (parent[n] < 0) break;
                n = static_cast<size_t>(parent[n]);
            }
            size_t d = depth[n] == kOnPath ? 0 : depth[n] + 1; // kOnPath: n is the root that ended the walk
            for (size_t k = path.size(); k-- > 0;) depth[path[k]] = d++;
            if (depth[i] > kMaxNodeDepth)
                fail(indexed("nodes", i) + ": the node hierarchy is deeper than " +
                     std::to_string(kMaxNodeDepth) + " levels");
        }
        parent_ = std::move(parent);
    }

    // glTF 2.0, 3.5 "Scenes": `scene` (else the first scene, or none) says what to show. A scene without
    // nodes, or a file without scenes or nodes, loads as an empty scene; without any scene every parentless
    // node is shown. Meshes no node draws stay in the model, unshown, and a save writes them back (as
    // Blender keeps them, as mesh data without objects).
    void readRoots() {
        const json& scenes = arrayOf("scenes");
        if (doc_.contains("scene")) {
            sceneIndex_ = doc_["scene"].get<int>();
            checkIndex(sceneIndex_, scenes.size(), "/scene", "scene");
        } else if (!scenes.empty()) {
            sceneIndex_ = 0;
        } else {
            for (size_t i = 0; i < scene_.nodes.size(); ++i)
                if (parent_[i] < 0) scene_.roots.push_back(static_cast<int>(i));
            if (!scene_.nodes.empty())
                scene_.warnings.push_back("the file has no scene; every parentless node is shown");
            warnUndrawnMeshes();
            return;
        }
        const json& s = scenes[static_cast<size_t>(sceneIndex_)];
        const std::string ptr = indexed("scenes", static_cast<size_t>(sceneIndex_));
        scene_.name = s.value("name", "");
        for (const auto& r : s.value("nodes", json::array())) {
            int root = r.get<int>();
            checkIndex(root, scene_.nodes.size(), ptr + "/nodes", "node");
            if (parent_[static_cast<size_t>(root)] >= 0)
                fail(ptr + "/nodes: root node " + std::to_string(root) + " is also a child of node " +
                     std::to_string(parent_[static_cast<size_t>(root)]));
            scene_.roots.push_back(root);
        }
        scene_.rootsFromFile = true;
        scene_.sceneExtensions = keeper_.keep(s, ptr);
        if (scene_.roots.empty() && !scene_.nodes.empty())
            scene_.warnings.push_back(ptr + "/nodes: the scene has no nodes; its " +
                                      std::to_string(scene_.nodes.size()) +
                                      " node(s) are kept outside it, and the scene is empty");
        warnUndrawnMeshes();
    }

    void warnUndrawnMeshes() {
        std::vector<char> drawn(scene_.meshes.size(), 0);
        for (const Node& n : scene_.nodes)
            if (n.mesh >= 0) drawn[static_cast<size_t>(n.mesh)] = 1;
        size_t undrawn = 0;
        std::string first;
        for (size_t m = 0; m < drawn.size(); ++m)
            if (!drawn[m] && undrawn++ == 0) first = indexed("meshes", m);
        if (undrawn)
            scene_.warnings.push_back(first + ": " + std::to_string(undrawn) + " of the " +
                                      std::to_string(scene_.meshes.size()) +
                                      " mesh(es) are drawn by no node; they are kept (a save writes them "
                                      "back) but not shown");
    }

    void keepSkinExtensions() {
        const json& skins = arrayOf("skins");
        for (size_t i = 0; i < skins.size() && i < scene_.skins.size(); ++i)
            scene_.skins[i].extensions = keeper_.keep(skins[i], indexed("skins", i));
    }

    void readRootExtension() {
        scene_.extensions = keeper_.keep(doc_, "", {"KHR_lights_punctual", kEaselExtension});
        auto ext = doc_.find("extensions");
        if (ext == doc_.end() || !ext->contains(kEaselExtension)) return;
        readSceneExtension((*ext)[kEaselExtension], std::string("/extensions/") + kEaselExtension, scene_);
    }

    const tinygltf::Model& model_;
    const json& doc_;
    AccessorReader reader_;
    Scene scene_;
    gltfext::ExtensionKeeper keeper_; // after scene_: it adds to scene_.warnings
    int sceneIndex_ = 0;
    std::vector<int> parent_;
};

// The files the scene's own settings name (the paper height map) follow the rule of its URIs: resolved
// against the scene's folder and used only inside it or a trusted folder (io/files.h). One that leaves them
// is dropped with a warning: the procedural paper is used.
void confineSceneFiles(Scene& scene, const std::string& folder) {
    auto it = scene.stylization.params.find("substrateTexture");
    if (it == scene.stylization.params.end()) return;
    auto* file = std::get_if<std::string>(&it->second);
    if (!file || file->empty()) return;
    ConfinedPath c = confinePath(*file, folder, "the scene's folder");
    const std::string field = std::string("/extensions/") + kEaselExtension + "/params/substrateTexture";
    if (c.ok()) {
        *file = c.path;
        return;
    }
    scene.warnings.push_back(field + ": " + c.reason + "; the procedural paper is used");
    scene.stylization.params.erase(it);
}

Scene importFromBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
    if (bytes.empty()) fail("file is empty");
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    GlbChunks glb;
    if (binary) glb = glbChunks(bytes);
    const std::string_view text =
        binary ? std::string_view(glb.json)
               : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (auto e = checkJsonDepth(text)) fail(*e);
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) { // parse_error, or out_of_range for a number like 1e99999
        fail("not a glTF file (invalid JSON: " + plainJsonMessage(e.what()) + ")");
    }
    if (auto e = checkGltfTypes(doc)) fail(*e);
    checkGltfCounts(doc);
    checkExtensionsRequired(doc);
    if (auto e =
            checkGltfRanges(doc, binary ? std::optional<uint64_t>(glb.binSize.value_or(0)) : std::nullopt))
        fail(*e);
    if (auto e = checkGltfUris(doc)) fail(*e);

    // tinygltf reads a Draco primitive's indices accessor only with a buffer view: gltf_draco.h.
    std::string forTinygltf;
    std::vector<unsigned char> glbForTinygltf;
    std::string_view tinygltfText = text;
    const std::vector<unsigned char>* tinygltfBytes = &bytes;
    if (auto patched = dracoDocumentForTinygltf(doc)) {
        forTinygltf = patched->dump();
        tinygltfText = forTinygltf;
        if (binary) {
            glbForTinygltf = replaceGlbJson(bytes, forTinygltf);
            tinygltfBytes = &glbForTinygltf;
        }
    }

    SceneFolder folder(path);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&keepEncodedImage, nullptr);
    loader.SetStoreOriginalJSONForExtrasAndExtensions(false);
    loader.SetFsCallbacks(folder.callbacks());
    tinygltf::Model model;
    std::string err, warn;
    const std::string base = folder.root();
    bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, tinygltfBytes->data(),
                                                   static_cast<unsigned>(tinygltfBytes->size()), base)
                     : loader.LoadASCIIFromString(&model, &err, &warn, tinygltfText.data(),
                                                  static_cast<unsigned>(tinygltfText.size()), base);
    if (!folder.refusal().empty()) fail(folder.refusal());
    if (!ok) fail("cannot read the glTF data: " + firstLine(err.empty() ? warn : err));
    decodeDracoPrimitives(model, doc); // KHR_draco_mesh_compression: io/gltf/gltf_draco.h
    Scene scene = GltfImporter(model, doc).run();
    confineSceneFiles(scene, base);
    importAnimations(model, scene); // node TRS and morph-weight animations: io/gltf_animation.h
    updatePoses(scene);             // skins and morph weights as the file sets them: scene/deform.h
    return scene;
}

} // namespace

Scene importGltf(const std::string& path) {
    // A glTF file (and tinygltf's sizes) are 32-bit; readFileBytes refuses anything but a regular file.
    const std::vector<unsigned char> bytes = readFileBytes(path, std::numeric_limits<uint32_t>::max());
    try {
        return importFromBytes(path, bytes);
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(path + ": out of memory while reading (file too large or corrupt)");
    } catch (const std::length_error&) {
        throw std::runtime_error(path +
                                 ": a size in the file is too large to hold in memory (corrupt file?)");
    } catch (const json::exception& e) {
        throw std::runtime_error(path + ": malformed glTF (" + plainJsonMessage(e.what()) + ")");
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + boundedLine(e.what()));
    }
}

} // namespace easel
