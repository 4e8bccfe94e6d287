#include "io/gltf/gltf_draco.h"

#include "io/gltf/gltf_accessor.h"
#include "scene/message.h"

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <cstring>
#include <map>
#include <memory>

namespace easel::gltfread {

using nlohmann::json;

namespace {

// Every point's value of `att` as `comps` components of type T, packed.
template <typename T>
bool convert(const draco::PointAttribute& att, uint32_t points, int comps, std::vector<unsigned char>& out) {
    const size_t element = sizeof(T) * static_cast<size_t>(comps);
    out.resize(element * points);
    T value[4] = {};
    for (uint32_t i = 0; i < points; ++i) {
        if (!att.ConvertValue<T>(att.mapped_index(draco::PointIndex(i)), static_cast<int8_t>(comps), value))
            return false;
        std::memcpy(out.data() + element * i, value, element);
    }
    return true;
}

bool convertAttribute(int componentType, const draco::PointAttribute& att, uint32_t points, int comps,
                      std::vector<unsigned char>& out) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return convert<int8_t>(att, points, comps, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return convert<uint8_t>(att, points, comps, out);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return convert<int16_t>(att, points, comps, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return convert<uint16_t>(att, points, comps, out);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return convert<uint32_t>(att, points, comps, out);
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return convert<float>(att, points, comps, out);
    default:
        return false;
    }
}

// A new buffer holding `bytes` and a buffer view over all of it; returns the view's index.
int addView(tinygltf::Model& model, std::vector<unsigned char>&& bytes) {
    tinygltf::BufferView view;
    view.byteOffset = 0;
    view.byteLength = bytes.size();
    view.byteStride = 0;
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes);
    model.buffers.push_back(std::move(buffer));
    view.buffer = static_cast<int>(model.buffers.size() - 1);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
}

// Points `accessor` at the decoded `bytes`.
void repoint(tinygltf::Model& model, tinygltf::Accessor& accessor, std::vector<unsigned char>&& bytes) {
    accessor.bufferView = addView(model, std::move(bytes));
    accessor.byteOffset = 0;
    accessor.sparse.isSparse = false; // the decoded values are the values
    accessor.sparse.count = 0;
}

class DracoDecoder {
  public:
    explicit DracoDecoder(tinygltf::Model& model) : model_(model) {}

    void primitive(size_t m, size_t k, const json& ext) {
        const std::string prim = indexed("meshes", m) + "/primitives/" + std::to_string(k);
        const std::string ptr = prim + "/extensions/" + kDracoExtension;
        if (!ext.is_object()) fail(ptr + ": expected an object");
        if (!ext.contains("bufferView")) fail(ptr + "/bufferView: missing");
        if (!ext.contains("attributes") || !ext["attributes"].is_object())
            fail(ptr + "/attributes: missing (an object of attribute names and Draco ids)");
        if (m >= model_.meshes.size() || k >= model_.meshes[m].primitives.size())
            fail(prim + ": the primitive was not read");
        const int bv = ext["bufferView"].get<int>();
        checkIndex(bv, model_.bufferViews.size(), ptr + "/bufferView", "buffer view");
        const draco::Mesh& dm = decoded(bv, ptr + "/bufferView");
        tinygltf::Primitive& gp = model_.meshes[m].primitives[k];

        if (gp.indices >= 0) {
            checkIndex(gp.indices, model_.accessors.size(), prim + "/indices", "accessor");
            tinygltf::Accessor& a = model_.accessors[static_cast<size_t>(gp.indices)];
            const uint64_t n = uint64_t(dm.num_faces()) * 3;
            if (a.count != n)
                fail(prim + "/indices: accessor " + std::to_string(gp.indices) + " has " +
                     std::to_string(a.count) + " elements, the Draco mesh (buffer view " +
                     std::to_string(bv) + ") has " + std::to_string(dm.num_faces()) + " triangles (" +
                     std::to_string(n) + " indices)");
            if (claim(gp.indices, bv, prim + "/indices")) {
                std::vector<unsigned char> bytes(static_cast<size_t>(n) * 4);
                for (uint32_t f = 0; f < dm.num_faces(); ++f) {
                    const draco::Mesh::Face& face = dm.face(draco::FaceIndex(f));
                    for (int c = 0; c < 3; ++c) {
                        const uint32_t v = face[static_cast<size_t>(c)].value();
                        std::memcpy(&bytes[(size_t(f) * 3 + static_cast<size_t>(c)) * 4], &v, 4);
                    }
                }
                a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
                repoint(model_, a, std::move(bytes));
            }
        }

        const json& attributes = ext["attributes"];
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
            const std::string ap = ptr + "/attributes/" + it.key();
            if (!it->is_number_unsigned())
                fail(ap + ": expected a Draco attribute id (a non-negative integer)");
            auto pa = gp.attributes.find(it.key());
            if (pa == gp.attributes.end())
                fail(ap + ": the primitive has no " + it.key() + " attribute (" + prim + "/attributes)");
            const std::string where = prim + "/attributes/" + it.key();
            checkIndex(pa->second, model_.accessors.size(), where, "accessor");
            const uint64_t id = it->get<uint64_t>();
            const draco::PointAttribute* att =
                id > UINT32_MAX ? nullptr : dm.GetAttributeByUniqueId(static_cast<uint32_t>(id));
            if (!att)
                fail(ap + ": the Draco mesh (buffer view " + std::to_string(bv) + ") has no attribute " +
                     std::to_string(id));
            tinygltf::Accessor& a = model_.accessors[static_cast<size_t>(pa->second)];
            const std::string acc = "accessor " + std::to_string(pa->second);
            const int comps = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
            if (comps < 1 || comps > 4)
                fail(where + ": " + acc + " is " + typeName(a.type) +
                     "; Draco attributes are SCALAR to VEC4");
            if (att->num_components() != comps)
                fail(ap + ": the Draco attribute has " + std::to_string(att->num_components()) +
                     " components, " + acc + " (" + where + ") is " + typeName(a.type));
            if (a.count != dm.num_points())
                fail(where + ": " + acc + " has " + std::to_string(a.count) +
                     " elements, the Draco mesh has " + std::to_string(dm.num_points()) + " points");
            if (!att->is_mapping_identity() && att->indices_map_size() < dm.num_points())
                fail(ap + ": the Draco attribute maps " + std::to_string(att->indices_map_size()) +
                     " of the " + std::to_string(dm.num_points()) + " points");
            if (!claim(pa->second, bv, where)) continue;
            std::vector<unsigned char> bytes;
            if (!convertAttribute(a.componentType, *att, dm.num_points(), comps, bytes))
                fail(ap + ": the Draco attribute's values cannot be read as " +
                     componentName(a.componentType) + " (" + acc + ")");
            repoint(model_, a, std::move(bytes));
        }
    }

  private:
    // The Draco mesh of buffer view `bv`, decoded once however many primitives name it.
    const draco::Mesh& decoded(int bv, const std::string& ptr) {
        auto it = meshes_.find(bv);
        if (it != meshes_.end()) return *it->second;
        const tinygltf::BufferView& view = model_.bufferViews[static_cast<size_t>(bv)];
        const std::string vp = indexed("bufferViews", static_cast<size_t>(bv));
        checkIndex(view.buffer, model_.buffers.size(), vp + "/buffer", "buffer");
        const auto& data = model_.buffers[static_cast<size_t>(view.buffer)].data;
        uint64_t end = 0;
        if (!add64(view.byteOffset, view.byteLength, end) || end > data.size())
            fail(ptr + ": buffer view " + std::to_string(bv) + " (bytes " + std::to_string(view.byteOffset) +
                 " + " + std::to_string(view.byteLength) + ") lies past the end of buffer " +
                 std::to_string(view.buffer) + " (" + std::to_string(data.size()) + " bytes)");
        draco::DecoderBuffer in;
        in.Init(reinterpret_cast<const char*>(data.data()) + view.byteOffset, view.byteLength);
        draco::Decoder decoder;
        auto result = decoder.DecodeMeshFromBuffer(&in);
        if (!result.ok() || !result.value())
            fail(ptr + ": buffer view " + std::to_string(bv) + " is not a Draco mesh Easel can decode (" +
                 boundedLine(result.status().error_msg_string()) + ")");
        return *meshes_.emplace(bv, std::move(result).value()).first->second;
    }

    // True when `accessor` is to be filled from Draco buffer view `bv`; false when it already was (two
    // primitives may share a compressed mesh). An accessor filled from two Draco meshes is refused.
    bool claim(int accessor, int bv, const std::string& where) {
        auto [it, fresh] = source_.emplace(accessor, bv);
        if (fresh) return true;
        if (it->second != bv)
            fail(where + ": accessor " + std::to_string(accessor) + " is decoded from Draco buffer views " +
                 std::to_string(it->second) + " and " + std::to_string(bv) +
                 " (a compressed accessor belongs to one)");
        return false;
    }

    tinygltf::Model& model_;
    std::map<int, std::unique_ptr<draco::Mesh>> meshes_; // by buffer view
    std::map<int, int> source_;                          // accessor -> the Draco buffer view it came from
};

} // namespace

std::optional<json> dracoDocumentForTinygltf(const json& doc) {
    std::optional<json> out;
    auto meshes = doc.find("meshes");
    auto accessors = doc.find("accessors");
    if (meshes == doc.end() || !meshes->is_array() || accessors == doc.end() || !accessors->is_array())
        return out;
    for (size_t m = 0; m < meshes->size(); ++m) {
        auto prims = (*meshes)[m].find("primitives");
        if (prims == (*meshes)[m].end() || !prims->is_array()) continue;
        for (size_t k = 0; k < prims->size(); ++k) {
            const json& pr = (*prims)[k];
            auto ext = pr.find("extensions");
            if (ext == pr.end() || !ext->is_object() || !ext->contains(kDracoExtension)) continue;
            const json& d = (*ext)[kDracoExtension];
            if (!pr.contains("indices") || !d.is_object() || !d.contains("bufferView")) continue;
            const size_t i = pr["indices"].get<size_t>();
            if (i >= accessors->size() || (*accessors)[i].contains("bufferView")) continue;
            if (!out) out = doc;
            (*out)["accessors"][i]["bufferView"] = d["bufferView"];
        }
    }
    return out;
}

void decodeDracoPrimitives(tinygltf::Model& model, const json& doc) {
    auto meshes = doc.find("meshes");
    if (meshes == doc.end() || !meshes->is_array()) return;
    DracoDecoder decoder(model);
    for (size_t m = 0; m < meshes->size(); ++m) {
        auto prims = (*meshes)[m].find("primitives");
        if (prims == (*meshes)[m].end() || !prims->is_array()) continue;
        for (size_t k = 0; k < prims->size(); ++k) {
            const json& pr = (*prims)[k];
            auto ext = pr.find("extensions");
            if (ext == pr.end() || !ext->is_object()) continue;
            if (auto d = ext->find(kDracoExtension); d != ext->end()) decoder.primitive(m, k, *d);
        }
    }
}

} // namespace easel::gltfread
