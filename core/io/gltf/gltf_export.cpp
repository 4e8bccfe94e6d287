#include "io/gltf/gltf_export.h"

#include "io/atomic_file.h"
#include "io/gltf/easel_extension.h"
#include "io/gltf/gltf_animation.h"
#include "io/gltf/gltf_extensions.h"
#include "io/gltf/gltf_import.h"
#include "io/mesh/primitive_builder.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

namespace easel {
namespace {

using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::vector<unsigned char> encodePng(const Texture& t) {
    std::vector<unsigned char> out;
    OIIO::Filesystem::IOVecOutput proxy(out);
    auto writer = OIIO::ImageOutput::create("texture.png");
    if (!writer) throw std::runtime_error("cannot create a PNG encoder for texture '" + t.name + "'");
    OIIO::ImageSpec spec(t.width, t.height, t.channels, OIIO::TypeDesc::UINT8);
    void* p = &proxy;
    spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &p);
    if (!writer->open("texture.png", spec) || !writer->write_image(OIIO::TypeDesc::UINT8, t.pixels.data()) ||
        !writer->close())
        throw std::runtime_error("cannot encode texture '" + t.name + "' as PNG (" + writer->geterror() +
                                 ")");
    return out;
}

class GltfWriter {
  public:
    explicit GltfWriter(const Scene& scene) : scene_(scene) {}

    json build() {
        doc_["asset"] = {{"version", "2.0"}, {"generator", "Easel"}};
        writeTextures();
        writeMaterials();
        writeMeshes();
        writeCameras();
        writeLights();
        writeSkins();
        writeNodes();
        writeAnimations();
        json root = json::object();
        if (json r = roots(); !r.empty()) root["nodes"] = r; // glTF: a scene's nodes are never an empty array
        if (!scene_.name.empty()) root["name"] = scene_.name;
        restore(root, scene_.sceneExtensions);
        doc_["scenes"] = json::array({root});
        doc_["scene"] = 0;
        doc_["extensions"][kEaselExtension] = writeSceneExtension(scene_);
        restore(doc_, scene_.extensions);
        // Every extension the file holds, kept ones (and those nested in them) included; Draco never (meshes
        // are written uncompressed). Required: the kept ones the loaded file required.
        gltfext::collectNames(doc_, used_);
        doc_["extensionsUsed"] = json(std::vector<std::string>(used_.begin(), used_.end()));
        std::vector<std::string> required;
        for (const std::string& r : scene_.extensionsRequired)
            if (used_.count(r) && std::find(required.begin(), required.end(), r) == required.end())
                required.push_back(r);
        if (!required.empty()) doc_["extensionsRequired"] = required;
        if (!views_.empty()) doc_["bufferViews"] = views_;
        if (!accessors_.empty()) doc_["accessors"] = accessors_;
        return doc_;
    }

    std::vector<unsigned char>& binary() { return bin_; }

  private:
    int addView(const void* data, size_t bytes, int target) {
        while (bin_.size() % 4) bin_.push_back(0);
        json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
        if (target) v["target"] = target;
        const auto* b = static_cast<const unsigned char*>(data);
        bin_.insert(bin_.end(), b, b + bytes);
        views_.push_back(v);
        return static_cast<int>(views_.size() - 1);
    }

    int addAccessor(const void* data, size_t count, int componentType, const char* type, int components,
                    int target, bool minMax = false) {
        const size_t compSize = componentType == kUnsignedShort ? 2 : 4;
        int view = addView(data, count * compSize * static_cast<size_t>(components), target);
        json a = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
        if (minMax && componentType == kFloat && count > 0) {
            const float* f = static_cast<const float*>(data);
            std::vector<float> lo(f, f + components), hi(f, f + components);
            for (size_t i = 0; i < count; ++i)
                for (int c = 0; c < components; ++c) {
                    float x = f[i * static_cast<size_t>(components) + static_cast<size_t>(c)];
                    lo[static_cast<size_t>(c)] = std::min(lo[static_cast<size_t>(c)], x);
                    hi[static_cast<size_t>(c)] = std::max(hi[static_cast<size_t>(c)], x);
                }
            a["min"] = lo;
            a["max"] = hi;
        }
        accessors_.push_back(a);
        return static_cast<int>(accessors_.size() - 1);
    }

    // Node animations: io/gltf_animation.h.
    void writeAnimations() {
        json a = exportAnimations(scene_, [&](const std::vector<float>& d, int n, bool minMax) {
            const char* type = n == 1 ? "SCALAR" : n == 3 ? "VEC3" : "VEC4";
            return addAccessor(d.data(), d.size() / static_cast<size_t>(n), kFloat, type, n, 0, minMax);
        });
        if (!a.empty()) doc_["animations"] = a;
    }

    json textureInfo(const TextureRef& r, const char* strengthKey = nullptr) {
        json j = {{"index", r.texture}};
        if (r.texCoord) j["texCoord"] = r.texCoord;
        if (strengthKey && r.strength != 1.0f) j[strengthKey] = r.strength;
        if (r.hasTransform) {
            j["extensions"]["KHR_texture_transform"] = {{"offset", {r.offset.x, r.offset.y}},
                                                        {"scale", {r.scale.x, r.scale.y}},
                                                        {"rotation", r.rotation}};
            used_.insert("KHR_texture_transform");
        }
        restore(j, r.extensions);
        return j;
    }
    // The object's kept extensions (io/gltf/gltf_extensions.h): textures are written one for one, in the
    // model's order, so texture indices in them stay as they are.
    void restore(json& object, const KeptExtensions& kept) const {
        gltfext::restore(object, kept, scene_.textures.size());
    }
    bool validTexture(const TextureRef& r) const {
        return r.texture >= 0 && static_cast<size_t>(r.texture) < scene_.textures.size();
    }

    void writeTextures() {
        if (scene_.textures.empty()) return;
        std::map<std::tuple<int, int, int, int>, int> samplerIndex;
        json samplers = json::array(), images = json::array(), textures = json::array();
        for (const Texture& t : scene_.textures) {
            json tex = json::object();
            if (!t.name.empty()) tex["name"] = t.name;
            if (t.sampler >= 0 || t.magFilter >= 0 || t.minFilter >= 0 || t.wrapS != 10497 ||
                t.wrapT != 10497) {
                auto key = std::make_tuple(t.magFilter, t.minFilter, t.wrapS, t.wrapT);
                auto it = samplerIndex.find(key);
                if (it == samplerIndex.end()) {
                    json s = {{"wrapS", t.wrapS}, {"wrapT", t.wrapT}};
                    if (t.magFilter >= 0) s["magFilter"] = t.magFilter;
                    if (t.minFilter >= 0) s["minFilter"] = t.minFilter;
                    samplers.push_back(s);
                    it = samplerIndex.emplace(key, static_cast<int>(samplers.size() - 1)).first;
                }
                tex["sampler"] = it->second;
            }
            // Encoded bytes go back unchanged (lossless); decoded-only pixels are encoded as PNG.
            std::vector<unsigned char> png;
            const std::vector<unsigned char>* bytes = &t.encoded;
            std::string mime = t.mimeType;
            if (t.encoded.empty() && !t.pixels.empty() && t.width > 0 && t.height > 0) {
                png = encodePng(t);
                bytes = &png;
                mime = "image/png";
            }
            json img = json::object();
            if (!t.name.empty()) img["name"] = t.name;
            if (!bytes->empty()) {
                if (mime.empty()) mime = (*bytes)[0] == 0x89 ? "image/png" : "image/jpeg";
                img["bufferView"] = addView(bytes->data(), bytes->size(), 0);
                img["mimeType"] = mime;
            } else if (!t.uri.empty()) {
                img["uri"] = t.uri; // the image could not be read at import: keep the reference
            }
            if (img.contains("bufferView") || img.contains("uri")) {
                images.push_back(img);
                tex["source"] = images.size() - 1;
            }
            restore(tex, t.extensions);
            textures.push_back(tex);
        }
        if (!samplers.empty()) doc_["samplers"] = samplers;
        if (!images.empty()) doc_["images"] = images;
        doc_["textures"] = textures;
    }

    void writeMaterials() {
        if (scene_.materials.empty()) return;
        json materials = json::array();
        for (const Material& m : scene_.materials) {
            json j = json::object();
            if (!m.name.empty()) j["name"] = m.name;
            json pbr = json::object();
            if (m.baseColorFactor != glm::vec4(1.0f))
                pbr["baseColorFactor"] = {m.baseColorFactor.r, m.baseColorFactor.g, m.baseColorFactor.b,
                                          m.baseColorFactor.a};
            if (validTexture(m.baseColorTexture)) pbr["baseColorTexture"] = textureInfo(m.baseColorTexture);
            if (m.metallicFactor != 1.0f) pbr["metallicFactor"] = m.metallicFactor;
            if (m.roughnessFactor != 1.0f) pbr["roughnessFactor"] = m.roughnessFactor;
            if (validTexture(m.metallicRoughnessTexture))
                pbr["metallicRoughnessTexture"] = textureInfo(m.metallicRoughnessTexture);
            j["pbrMetallicRoughness"] = pbr;
            if (validTexture(m.normalTexture)) j["normalTexture"] = textureInfo(m.normalTexture, "scale");
            if (validTexture(m.occlusionTexture))
                j["occlusionTexture"] = textureInfo(m.occlusionTexture, "strength");
            if (validTexture(m.emissiveTexture)) j["emissiveTexture"] = textureInfo(m.emissiveTexture);
            if (m.emissiveFactor != glm::vec3(0.0f))
                j["emissiveFactor"] = {m.emissiveFactor.r, m.emissiveFactor.g, m.emissiveFactor.b};
            if (m.emissiveStrength != 1.0f) {
                j["extensions"]["KHR_materials_emissive_strength"] = {
                    {"emissiveStrength", m.emissiveStrength}};
                used_.insert("KHR_materials_emissive_strength");
            }
            if (m.alphaMode == AlphaMode::Mask) {
                j["alphaMode"] = "MASK";
                if (m.alphaCutoff != 0.5f) j["alphaCutoff"] = m.alphaCutoff;
            } else if (m.alphaMode == AlphaMode::Blend) {
                j["alphaMode"] = "BLEND";
            }
            if (m.doubleSided) j["doubleSided"] = true;
            j["extensions"][kEaselExtension] = writeMaterialExtension(m);
            restore(j, m.extensions);
            materials.push_back(j);
        }
        doc_["materials"] = materials;
    }

    json writePrimitive(const Primitive& p) {
        const bool mapped = hasSourceMapping(p);
        const size_t nv = mapped ? p.sourceVertexCount : p.mesh.n_vertices();
        std::vector<std::array<uint32_t, 3>> tris = mapped ? p.sourceTriangles : p.triangles;
        bool trisFit = tris.size() == p.mesh.n_faces() || mapped;
        for (const auto& t : tris) trisFit = trisFit && t[0] < nv && t[1] < nv && t[2] < nv;
        if (!trisFit) { // hand-built or edited: take the faces themselves
            tris.clear();
            for (auto f : p.mesh.faces()) {
                std::array<uint32_t, 3> t{};
                int i = 0;
                for (auto v : p.mesh.fv_range(f))
                    if (i < 3) t[static_cast<size_t>(i++)] = static_cast<uint32_t>(v.idx());
                tris.push_back(t);
            }
        }
        json attributes = json::object();
        std::vector<float> buf;
        auto gather = [&](int components, auto get) {
            buf.assign(nv * static_cast<size_t>(components), 0.0f);
            for (size_t v = 0; v < nv; ++v)
                get(OpenMesh::VertexHandle(static_cast<int>(v)), &buf[v * static_cast<size_t>(components)]);
        };
        const TriMesh& m = p.mesh;
        gather(3, [&](OpenMesh::VertexHandle v, float* o) {
            const auto& q = m.point(v);
            o[0] = q[0], o[1] = q[1], o[2] = q[2];
        });
        attributes["POSITION"] = addAccessor(buf.data(), nv, kFloat, "VEC3", 3, kArrayBuffer, true);
        if (p.hasNormals) {
            gather(3, [&](OpenMesh::VertexHandle v, float* o) {
                const auto& q = m.normal(v);
                o[0] = q[0], o[1] = q[1], o[2] = q[2];
            });
            attributes["NORMAL"] = addAccessor(buf.data(), nv, kFloat, "VEC3", 3, kArrayBuffer);
        }
        if (p.tangents.size() == m.n_vertices()) {
            gather(4, [&](OpenMesh::VertexHandle v, float* o) {
                const glm::vec4& t = p.tangents[static_cast<size_t>(v.idx())];
                o[0] = t.x, o[1] = t.y, o[2] = t.z, o[3] = t.w;
            });
            attributes["TANGENT"] = addAccessor(buf.data(), nv, kFloat, "VEC4", 4, kArrayBuffer);
        }
        if (p.hasTexcoords) {
            gather(2, [&](OpenMesh::VertexHandle v, float* o) {
                const auto& t = m.texcoord2D(v);
                o[0] = t[0], o[1] = t[1];
            });
            attributes["TEXCOORD_0"] = addAccessor(buf.data(), nv, kFloat, "VEC2", 2, kArrayBuffer);
        }
        if (p.texcoords1.size() == m.n_vertices()) {
            gather(2, [&](OpenMesh::VertexHandle v, float* o) {
                const glm::vec2& t = p.texcoords1[static_cast<size_t>(v.idx())];
                o[0] = t.x, o[1] = t.y;
            });
            attributes["TEXCOORD_1"] = addAccessor(buf.data(), nv, kFloat, "VEC2", 2, kArrayBuffer);
        }
        if (p.hasColors) {
            gather(4, [&](OpenMesh::VertexHandle v, float* o) {
                const auto& c = m.color(v);
                o[0] = c[0], o[1] = c[1], o[2] = c[2], o[3] = c[3];
            });
            attributes["COLOR_0"] = addAccessor(buf.data(), nv, kFloat, "VEC4", 4, kArrayBuffer);
        }
        for (int c = 0; c < kControlMapCount; ++c) {
            const ControlMap map = static_cast<ControlMap>(c);
            if (!p.painted.painted(map) || p.painted.values(map).size() < nv) continue;
            attributes[kPaintedAttributeNames[c]] =
                addAccessor(p.painted.values(map).data(), nv, kFloat, "VEC3", 3, kArrayBuffer);
        }
        json prim = json::object();
        if (!tris.empty()) {
            if (nv <= 65535) {
                std::vector<uint16_t> idx;
                idx.reserve(tris.size() * 3);
                for (const auto& t : tris)
                    for (uint32_t i : t) idx.push_back(static_cast<uint16_t>(i));
                prim["indices"] =
                    addAccessor(idx.data(), idx.size(), kUnsignedShort, "SCALAR", 1, kElementArrayBuffer);
            } else {
                prim["indices"] =
                    addAccessor(tris.data(), tris.size() * 3, kUnsignedInt, "SCALAR", 1, kElementArrayBuffer);
            }
        }
        if (p.material >= 0 && static_cast<size_t>(p.material) < scene_.materials.size())
            prim["material"] = p.material;
        writeDeformation(p, nv, attributes, prim);
        if (!p.keys.empty()) prim["extensions"][kEaselExtension] = writeKeys(p, mapped, nv);
        restore(prim, p.extensions);
        return prim;
    }

    // JOINTS_0 / WEIGHTS_0 and the morph targets of the first `nv` vertices (the source vertices when the
    // primitive keeps its source mapping: OpenMesh vertex v < sourceVertexCount is source vertex v).
    void writeDeformation(const Primitive& p, size_t nv, json& attributes, json& prim) {
        const size_t n = p.mesh.n_vertices();
        if (p.joints.size() == n && p.jointWeights.size() == n && n >= nv) {
            attributes["JOINTS_0"] =
                addAccessor(p.joints.data(), nv, kUnsignedShort, "VEC4", 4, kArrayBuffer);
            attributes["WEIGHTS_0"] = addAccessor(p.jointWeights.data(), nv, kFloat, "VEC4", 4, kArrayBuffer);
        }
        prim["attributes"] = attributes;
        prim["mode"] = 4;
        if (p.targets.empty()) return;
        json targets = json::array();
        for (const MorphTarget& t : p.targets) {
            json j = json::object();
            // glTF requires min and max on a target's POSITION accessor.
            if (t.positions.size() == n && n >= nv)
                j["POSITION"] = addAccessor(t.positions.data(), nv, kFloat, "VEC3", 3, kArrayBuffer, true);
            if (t.normals.size() == n && n >= nv)
                j["NORMAL"] = addAccessor(t.normals.data(), nv, kFloat, "VEC3", 3, kArrayBuffer);
            if (j.empty()) // a target without deltas (a file may hold one): zero position deltas stand in
                j["POSITION"] = addAccessor(std::vector<glm::vec3>(nv, glm::vec3(0.0f)).data(), nv, kFloat,
                                            "VEC3", 3, kArrayBuffer, true);
            targets.push_back(j);
        }
        prim["targets"] = targets;
    }

    json writeKeys(const Primitive& p, bool mapped, size_t nv) {
        std::vector<PrimitiveKeyRecord> records;
        for (int c = 0; c < kControlMapCount; ++c) {
            const auto& keys = p.keys.maps[static_cast<size_t>(c)];
            for (size_t i = 0; i < keys.size(); ++i) {
                const PaintKey& k = keys[i];
                PrimitiveKeyRecord r;
                r.map = static_cast<ControlMap>(c);
                r.indexInMap = i;
                r.time = k.time;
                r.interpolation = k.interpolation;
                // Copies of a source vertex share its value: the source vertex (first copy) speaks for all.
                std::vector<uint32_t> verts;
                std::vector<glm::vec3> vals;
                for (size_t e = 0; e < k.vertices.size() && e < k.values.size(); ++e) {
                    uint32_t v = k.vertices[e];
                    if (mapped ? v >= nv : v >= p.mesh.n_vertices()) continue;
                    verts.push_back(v);
                    vals.push_back(k.values[e]);
                }
                if (!verts.empty()) {
                    r.verticesAccessor =
                        addAccessor(verts.data(), verts.size(), kUnsignedInt, "SCALAR", 1, 0);
                    r.valuesAccessor = addAccessor(vals.data(), vals.size(), kFloat, "VEC3", 3, 0);
                }
                records.push_back(r);
            }
        }
        return writePrimitiveExtension(records);
    }

    void writeMeshes() {
        json meshes = json::array();
        for (const Mesh& mesh : scene_.meshes) {
            if (mesh.primitives.empty()) {
                meshIndex_.push_back(-1); // glTF needs at least one primitive: the mesh is left out
                continue;
            }
            json prims = json::array();
            for (const Primitive& p : mesh.primitives) prims.push_back(writePrimitive(p));
            json j = {{"primitives", prims}};
            if (!mesh.name.empty()) j["name"] = mesh.name;
            if (!mesh.weights.empty()) j["weights"] = mesh.weights;
            restore(j, mesh.extensions);
            meshes.push_back(j);
            meshIndex_.push_back(static_cast<int>(meshes.size() - 1));
        }
        if (!meshes.empty()) doc_["meshes"] = meshes;
    }

    void writeCameras() {
        if (scene_.cameras.empty()) return;
        json cameras = json::array();
        for (const Camera& c : scene_.cameras) {
            json j = json::object();
            if (!c.name.empty()) j["name"] = c.name;
            if (c.orthographic) {
                j["type"] = "orthographic";
                j["orthographic"] = {{"xmag", c.xmag},
                                     {"ymag", c.ymag},
                                     {"znear", c.znear},
                                     {"zfar", c.zfar > c.znear ? c.zfar : c.znear + 1000.0f}};
            } else {
                j["type"] = "perspective";
                json p = {{"yfov", c.yfov}, {"znear", c.znear}};
                if (c.aspectRatio > 0.0f) p["aspectRatio"] = c.aspectRatio;
                if (c.zfar > 0.0f) p["zfar"] = c.zfar;
                j["perspective"] = p;
            }
            restore(j, c.extensions);
            cameras.push_back(j);
        }
        doc_["cameras"] = cameras;
    }

    void writeLights() {
        if (scene_.lights.empty()) return;
        json lights = json::array();
        for (const Light& l : scene_.lights) {
            json j = {{"color", {l.color.r, l.color.g, l.color.b}}, {"intensity", l.intensity}};
            if (!l.name.empty()) j["name"] = l.name;
            j["type"] = l.type == LightType::Directional ? "directional"
                        : l.type == LightType::Point     ? "point"
                                                         : "spot";
            if (l.range > 0.0f && l.type != LightType::Directional) j["range"] = l.range;
            if (l.type == LightType::Spot)
                j["spot"] = {{"innerConeAngle", l.innerConeAngle}, {"outerConeAngle", l.outerConeAngle}};
            lights.push_back(j);
        }
        doc_["extensions"]["KHR_lights_punctual"] = {{"lights", lights}};
        used_.insert("KHR_lights_punctual");
    }

    // Skins whose joints all name nodes (a joint deleted in the editor leaves the skin out, and its meshes
    // are then saved unskinned: docs/file-format.md).
    void writeSkins() {
        json skins = json::array();
        for (const Skin& skin : scene_.skins) {
            bool valid = !skin.joints.empty() && skin.inverseBindMatrices.size() >= skin.joints.size();
            for (int j : skin.joints) valid = valid && j >= 0 && static_cast<size_t>(j) < scene_.nodes.size();
            if (!valid) {
                skinIndex_.push_back(-1);
                continue;
            }
            json j = {{"joints", skin.joints}};
            if (!skin.name.empty()) j["name"] = skin.name;
            if (skin.skeleton >= 0 && static_cast<size_t>(skin.skeleton) < scene_.nodes.size())
                j["skeleton"] = skin.skeleton;
            if (skin.hasInverseBindMatrices)
                j["inverseBindMatrices"] =
                    addAccessor(skin.inverseBindMatrices.data(), skin.joints.size(), kFloat, "MAT4", 16, 0);
            restore(j, skin.extensions);
            skins.push_back(j);
            skinIndex_.push_back(static_cast<int>(skins.size() - 1));
        }
        if (!skins.empty()) doc_["skins"] = skins;
    }

    void writeNodes() {
        if (scene_.nodes.empty()) return;
        json nodes = json::array();
        const size_t n = scene_.nodes.size();
        for (const Node& node : scene_.nodes) {
            json j = json::object();
            if (!node.name.empty()) j["name"] = node.name;
            const Transform& t = node.transform;
            if (t.useMatrix) {
                json m = json::array();
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) m.push_back(t.matrix[c][r]);
                j["matrix"] = m;
            } else {
                if (t.translation != glm::vec3(0.0f))
                    j["translation"] = {t.translation.x, t.translation.y, t.translation.z};
                if (t.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))
                    j["rotation"] = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
                if (t.scale != glm::vec3(1.0f)) j["scale"] = {t.scale.x, t.scale.y, t.scale.z};
            }
            if (node.mesh >= 0 && static_cast<size_t>(node.mesh) < meshIndex_.size() &&
                meshIndex_[static_cast<size_t>(node.mesh)] >= 0)
                j["mesh"] = meshIndex_[static_cast<size_t>(node.mesh)];
            if (node.camera >= 0 && static_cast<size_t>(node.camera) < scene_.cameras.size())
                j["camera"] = node.camera;
            if (j.contains("mesh")) {
                if (node.skin >= 0 && static_cast<size_t>(node.skin) < skinIndex_.size() &&
                    skinIndex_[static_cast<size_t>(node.skin)] >= 0)
                    j["skin"] = skinIndex_[static_cast<size_t>(node.skin)];
                if (!node.weights.empty()) j["weights"] = node.weights;
            }
            if (node.light >= 0 && static_cast<size_t>(node.light) < scene_.lights.size())
                j["extensions"]["KHR_lights_punctual"] = {{"light", node.light}};
            json children = json::array();
            for (int c : node.children)
                if (c >= 0 && static_cast<size_t>(c) < n) children.push_back(c);
            if (!children.empty()) j["children"] = children;
            json ext = writeNodeExtension(node);
            if (!ext.is_null()) j["extensions"][kEaselExtension] = ext;
            restore(j, node.extensions);
            nodes.push_back(j);
        }
        doc_["nodes"] = nodes;
    }

    json roots() const {
        json r = json::array();
        if (!scene_.roots.empty() || scene_.rootsFromFile) {
            for (int i : scene_.roots)
                if (i >= 0 && static_cast<size_t>(i) < scene_.nodes.size()) r.push_back(i);
            return r;
        }
        std::vector<char> isChild(scene_.nodes.size(), 0);
        for (const Node& node : scene_.nodes)
            for (int c : node.children)
                if (c >= 0 && static_cast<size_t>(c) < isChild.size()) isChild[static_cast<size_t>(c)] = 1;
        for (size_t i = 0; i < isChild.size(); ++i)
            if (!isChild[i]) r.push_back(i);
        return r;
    }

    const Scene& scene_;
    json doc_ = json::object();
    json views_ = json::array();
    json accessors_ = json::array();
    std::vector<unsigned char> bin_;
    std::vector<int> meshIndex_;
    std::vector<int> skinIndex_; // Scene::skins -> the file's skins (-1 = left out)
    std::set<std::string> used_;
};

void writeBytes(const std::string& path, const void* data, size_t size, const std::string& target) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out)
        throw std::runtime_error(target + ": cannot create the file (permission or directory missing?)");
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.flush();
    if (!out) throw std::runtime_error(target + ": write failed (disk full?)");
}

// ".NAME.pending" beside `path`.
std::string pendingName(const std::string& path) {
    const std::filesystem::path p(path);
    std::string name(".");
    name.append(p.filename().string());
    name.append(".pending");
    return (p.has_parent_path() ? p.parent_path() / name : std::filesystem::path(name)).string();
}

std::string dumpJson(const json& j, int indent) {
    return j.dump(indent, ' ', false, json::error_handler_t::replace);
}

} // namespace

void exportGltf(const Scene& scene, const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext != ".gltf" && ext != ".glb")
        throw std::runtime_error(path + ": unsupported output format '" + ext + "' (use .gltf or .glb)");
    GltfWriter writer(scene);
    json doc;
    try {
        doc = writer.build();
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
    std::vector<unsigned char>& bin = writer.binary();
    while (bin.size() % 4) bin.push_back(0);

    if (ext == ".glb") {
        if (!bin.empty()) doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
        std::string text = dumpJson(doc, -1);
        while (text.size() % 4) text.push_back(' ');
        const uint64_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
        if (total > 0xFFFFFFFFull)
            throw std::runtime_error(path + ": scene too large for a GLB file (over 4 GiB)");
        std::vector<unsigned char> out;
        out.reserve(total);
        auto u32 = [&](uint32_t v) {
            unsigned char b[4];
            std::memcpy(b, &v, 4);
            out.insert(out.end(), b, b + 4);
        };
        u32(0x46546C67u);
        u32(2);
        u32(static_cast<uint32_t>(total));
        u32(static_cast<uint32_t>(text.size()));
        u32(0x4E4F534Au);
        out.insert(out.end(), text.begin(), text.end());
        if (!bin.empty()) {
            u32(static_cast<uint32_t>(bin.size()));
            u32(0x004E4942u);
            out.insert(out.end(), bin.begin(), bin.end());
        }
        writeFileAtomically(path,
                            [&](const std::string& temp) { writeBytes(temp, out.data(), out.size(), path); });
        return;
    }

    // .gltf + .bin: see the header. A kill before the pending .gltf exists leaves the old pair (and an
    // uncommitted pending .bin that recovery removes); a kill after it is finished by recovery.
    const std::filesystem::path target(path);
    const std::string binName = target.stem().string() + ".bin";
    const std::string binPath = (target.parent_path() / binName).string();
    recoverInterruptedSave(path);
    if (!bin.empty()) doc["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", binName}}});
    const std::string text = dumpJson(doc, 1);
    if (bin.empty()) {
        writeFileAtomically(
            path, [&](const std::string& temp) { writeBytes(temp, text.data(), text.size(), path); });
        return;
    }
    const std::string pendingBin = pendingName(binPath), pendingGltf = pendingName(path);
    writeFileAtomically(pendingBin,
                        [&](const std::string& temp) { writeBytes(temp, bin.data(), bin.size(), binPath); });
    try {
        writeFileAtomically(
            pendingGltf, [&](const std::string& temp) { writeBytes(temp, text.data(), text.size(), path); });
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(pendingBin, ec);
        throw;
    }
    if (!recoverInterruptedSave(path))
        throw std::runtime_error(path + ": cannot put the saved files in place (folder not writable?)");
}

bool recoverInterruptedSave(const std::string& gltfPath) {
    namespace fs = std::filesystem;
    const fs::path target(gltfPath);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const std::string binPath = (dir / (target.stem().string() + ".bin")).string();
    const std::string pendingBin = pendingName(binPath), pendingGltf = pendingName(gltfPath);
    std::error_code ec;
    if (fs::exists(pendingGltf, ec)) {
        if (fs::exists(pendingBin, ec)) {
            fs::rename(pendingBin, binPath, ec);
            if (ec) return false;
            syncDirectory(dir.string());
        }
        fs::rename(pendingGltf, gltfPath, ec);
        if (ec) return false;
        syncDirectory(dir.string());
        return true;
    }
    if (fs::exists(pendingBin, ec)) fs::remove(pendingBin, ec);
    return false;
}

} // namespace easel
