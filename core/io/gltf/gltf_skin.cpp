#include "io/gltf/gltf_skin.h"

#include <cmath>

namespace easel::gltfread {

// JOINTS_0 / WEIGHTS_0 and the morph targets' POSITION and NORMAL deltas of a primitive of `n` vertices.
void readDeformation(const AccessorReader& reader, const tinygltf::Primitive& gp, const std::string& ptr,
                     size_t n, SourceGeometry& g, std::vector<std::string>& warnings) {
    const std::vector<int> floatOnly = {TINYGLTF_COMPONENT_TYPE_FLOAT};
    auto count = [&](size_t got, const std::string& ap, int accessor) {
        if (got != n)
            fail(ap + ": accessor " + std::to_string(accessor) + " has " + std::to_string(got) +
                 " elements, POSITION has " + std::to_string(n));
    };
    auto joints = gp.attributes.find("JOINTS_0"), weights = gp.attributes.find("WEIGHTS_0");
    if ((joints == gp.attributes.end()) != (weights == gp.attributes.end()))
        fail(ptr + "/attributes: " +
             (joints == gp.attributes.end() ? "WEIGHTS_0 without JOINTS_0" : "JOINTS_0 without WEIGHTS_0"));
    if (joints != gp.attributes.end()) {
        const std::string jp = ptr + "/attributes/JOINTS_0", wp = ptr + "/attributes/WEIGHTS_0";
        g.joints = reader.joints(joints->second, jp);
        count(g.joints.size(), jp, joints->second);
        int c = 0;
        g.jointWeights = toVectors<glm::vec4>(
            reader.floats(weights->second, {4},
                          {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                          wp, c),
            4);
        count(g.jointWeights.size(), wp, weights->second);
        for (size_t v = 0; v < n; ++v)
            for (int k = 0; k < 4; ++k)
                if (g.jointWeights[v][k] < 0.0f)
                    fail(wp + ": vertex " + std::to_string(v) + " has a negative weight");
        if (gp.attributes.count("JOINTS_1") || gp.attributes.count("WEIGHTS_1"))
            warnings.push_back(ptr + ": JOINTS_1 / WEIGHTS_1 ignored (only four joints per vertex)");
    }
    for (size_t t = 0; t < gp.targets.size(); ++t) {
        const std::string tp = ptr + "/targets/" + std::to_string(t);
        MorphTarget target;
        for (const auto& [name, accessor] : gp.targets[t]) {
            const std::string ap = tp + "/" + name;
            int c = 0;
            if (name == "POSITION" || name == "NORMAL") {
                auto deltas = toVectors<glm::vec3>(reader.floats(accessor, {3}, floatOnly, ap, c), 3);
                count(deltas.size(), ap, accessor);
                (name == "POSITION" ? target.positions : target.normals) = std::move(deltas);
            } else {
                warnings.push_back(ap + ": " + name + " deltas ignored (POSITION and NORMAL are used)");
            }
        }
        g.targets.push_back(std::move(target));
    }
}

// mesh.weights or node.weights: as many as the mesh has morph targets, every one finite.
std::vector<float> morphWeightList(const std::vector<double>& in, const std::string& ptr, size_t targets,
                                   const char* owner) {
    if (in.empty()) return {};
    if (in.size() != targets)
        fail(ptr + ": " + std::to_string(in.size()) + " weight(s), " + owner + " has " +
             std::to_string(targets) + " morph target(s)");
    std::vector<float> out(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
        out[i] = static_cast<float>(in[i]);
        if (!std::isfinite(out[i])) fail(ptr + "/" + std::to_string(i) + ": not a finite number");
    }
    return out;
}

void readSkins(const tinygltf::Model& model, const AccessorReader& reader, Scene& scene) {
    for (size_t si = 0; si < model.skins.size(); ++si) {
        const tinygltf::Skin& gs = model.skins[si];
        const std::string ptr = indexed("skins", si);
        Skin skin;
        skin.name = gs.name;
        if (gs.joints.empty()) fail(ptr + "/joints: a skin needs at least one joint");
        for (size_t j = 0; j < gs.joints.size(); ++j)
            checkIndex(gs.joints[j], scene.nodes.size(), ptr + "/joints/" + std::to_string(j), "node");
        skin.joints = gs.joints;
        if (gs.skeleton >= 0) checkIndex(gs.skeleton, scene.nodes.size(), ptr + "/skeleton", "node");
        skin.skeleton = gs.skeleton;
        skin.inverseBindMatrices.assign(skin.joints.size(), glm::mat4(1.0f));
        if (gs.inverseBindMatrices >= 0) {
            int c = 0;
            const auto flat = reader.floats(gs.inverseBindMatrices, {16}, {TINYGLTF_COMPONENT_TYPE_FLOAT},
                                            ptr + "/inverseBindMatrices", c);
            const size_t matrices = flat.size() / 16;
            if (matrices < skin.joints.size())
                fail(ptr + "/inverseBindMatrices: accessor " + std::to_string(gs.inverseBindMatrices) +
                     " has " + std::to_string(matrices) + " matrices, fewer than the " +
                     std::to_string(skin.joints.size()) + " joints");
            for (size_t j = 0; j < skin.joints.size(); ++j)
                for (int e = 0; e < 16; ++e)
                    skin.inverseBindMatrices[j][e / 4][e % 4] = flat[j * 16 + static_cast<size_t>(e)];
            skin.hasInverseBindMatrices = true;
        }
        scene.skins.push_back(std::move(skin));
    }
    // Every skinned node: a known skin, and its mesh's JOINTS_0 within the skin's joints.
    std::vector<int> poser(scene.meshes.size(), -1);
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        const Node& node = scene.nodes[i];
        const std::string ptr = indexed("nodes", i);
        if (node.skin >= 0) checkIndex(node.skin, scene.skins.size(), ptr + "/skin", "skin");
        if (node.mesh < 0) {
            if (node.skin >= 0) fail(ptr + "/skin: the node has no mesh to skin");
            continue;
        }
        const Mesh& mesh = scene.meshes[static_cast<size_t>(node.mesh)];
        if (node.skin >= 0) {
            const size_t jc = scene.skins[static_cast<size_t>(node.skin)].joints.size();
            for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
                const Primitive& p = mesh.primitives[pi];
                for (size_t v = 0; v < p.joints.size(); ++v)
                    for (int k = 0; k < 4; ++k)
                        if (p.joints[v][k] >= jc)
                            fail(indexed("meshes", static_cast<size_t>(node.mesh)) + "/primitives/" +
                                 std::to_string(pi) + "/attributes/JOINTS_0: vertex " +
                                 std::to_string(p.sourceVertex[v]) + " names joint " +
                                 std::to_string(p.joints[v][k]) + "; skin " + std::to_string(node.skin) +
                                 " (of " + ptr + ") has " + std::to_string(jc) + " joints");
            }
        }
        // A mesh drawn by several nodes shows one pose (scene/deform.h): say so when they differ.
        int& first = poser[static_cast<size_t>(node.mesh)];
        if (first < 0) {
            first = static_cast<int>(i);
            continue;
        }
        const Node& f = scene.nodes[static_cast<size_t>(first)];
        bool deformable = false;
        for (const Primitive& p : mesh.primitives) deformable |= p.deformable();
        if (deformable && (f.skin != node.skin || f.weights != node.weights))
            scene.warnings.push_back(
                ptr + ": draws mesh " + std::to_string(node.mesh) +
                " with another skin or other weights than " + indexed("nodes", static_cast<size_t>(first)) +
                "; both show the pose of " + indexed("nodes", static_cast<size_t>(first)));
    }
}

} // namespace easel::gltfread
