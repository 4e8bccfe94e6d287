#include "scene/deform.h"

#include "scene/scene.h"

#include <algorithm>
#include <cmath>

namespace easel {

size_t morphTargetCount(const Mesh& mesh) {
    size_t n = 0;
    for (const Primitive& p : mesh.primitives) n = std::max(n, p.targets.size());
    return n;
}

std::vector<float> morphWeights(const Scene& scene, int node, size_t count) {
    std::vector<float> w;
    if (node >= 0 && static_cast<size_t>(node) < scene.nodes.size()) {
        const Node& n = scene.nodes[static_cast<size_t>(node)];
        if (!n.weights.empty())
            w = n.weights;
        else if (n.mesh >= 0 && static_cast<size_t>(n.mesh) < scene.meshes.size())
            w = scene.meshes[static_cast<size_t>(n.mesh)].weights;
    }
    w.resize(count, 0.0f);
    return w;
}

std::vector<glm::mat4> jointMatrices(const Scene& scene, int skin, int node,
                                     const std::vector<glm::mat4>& world) {
    if (skin < 0 || static_cast<size_t>(skin) >= scene.skins.size()) return {};
    if (node < 0 || static_cast<size_t>(node) >= world.size()) return {};
    const glm::mat4& meshWorld = world[static_cast<size_t>(node)];
    const float det = glm::determinant(meshWorld);
    if (!(std::abs(det) > 0.0f) || !std::isfinite(det)) return {};
    const glm::mat4 toMesh = glm::inverse(meshWorld);
    const Skin& s = scene.skins[static_cast<size_t>(skin)];
    std::vector<glm::mat4> out(s.joints.size(), glm::mat4(1.0f));
    for (size_t j = 0; j < s.joints.size(); ++j) {
        const int jn = s.joints[j];
        if (jn < 0 || static_cast<size_t>(jn) >= world.size()) continue;
        const glm::mat4 ibm = j < s.inverseBindMatrices.size() ? s.inverseBindMatrices[j] : glm::mat4(1.0f);
        out[j] = toMesh * world[static_cast<size_t>(jn)] * ibm;
    }
    return out;
}

int addSkin(Scene& scene, int meshNode, size_t jointCount) {
    const int first = static_cast<int>(scene.nodes.size());
    Skin skin;
    for (size_t j = 0; j < jointCount; ++j) {
        const int n = static_cast<int>(scene.nodes.size());
        skin.joints.push_back(n);
        if (j == 0)
            scene.roots.push_back(n);
        else
            scene.nodes[static_cast<size_t>(first)].children.push_back(n); // glTF: joints share a root
        scene.nodes.push_back(Node{});
    }
    skin.inverseBindMatrices.assign(jointCount, glm::mat4(1.0f));
    scene.skins.push_back(std::move(skin));
    scene.nodes.at(static_cast<size_t>(meshNode)).skin = static_cast<int>(scene.skins.size()) - 1;
    return first;
}

namespace {

void posePrimitive(Primitive& p, const std::vector<float>& weights, const std::vector<glm::mat4>& joints) {
    const size_t n = p.mesh.n_vertices();
    p.posedPositions.resize(n);
    p.posedNormals.resize(n);
    const bool skinned = !joints.empty() && p.joints.size() == n && p.jointWeights.size() == n;
    for (size_t v = 0; v < n; ++v) {
        const OpenMesh::VertexHandle vh(static_cast<int>(v));
        const auto& q = p.mesh.point(vh);
        const auto& nn = p.mesh.normal(vh);
        glm::vec3 pos(q[0], q[1], q[2]), nor(nn[0], nn[1], nn[2]);
        for (size_t t = 0; t < p.targets.size() && t < weights.size(); ++t) {
            const float w = weights[t];
            if (w == 0.0f) continue;
            const MorphTarget& mt = p.targets[t];
            if (mt.positions.size() == n) pos += w * mt.positions[v];
            if (mt.normals.size() == n) nor += w * mt.normals[v];
        }
        if (skinned) {
            const glm::vec4& w = p.jointWeights[v];
            const glm::u16vec4& j = p.joints[v];
            glm::mat4 s(0.0f);
            float sum = 0.0f;
            for (int k = 0; k < 4; ++k) {
                if (w[k] == 0.0f || j[k] >= joints.size()) continue;
                s += w[k] * joints[j[k]];
                sum += w[k];
            }
            if (sum != 0.0f) {
                pos = glm::vec3(s * glm::vec4(pos, 1.0f));
                nor = glm::mat3(s) * nor;
            }
        }
        const float len = glm::length(nor);
        p.posedPositions[v] = pos;
        p.posedNormals[v] = len > 0.0f && std::isfinite(len) ? nor / len : nor;
    }
    ++p.poseVersion;
}

} // namespace

bool updatePoses(Scene& scene) {
    // The node that poses each mesh: the first one that draws it.
    std::vector<int> poser(scene.meshes.size(), -1);
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        const int m = scene.nodes[i].mesh;
        if (m >= 0 && static_cast<size_t>(m) < poser.size() && poser[static_cast<size_t>(m)] < 0)
            poser[static_cast<size_t>(m)] = static_cast<int>(i);
    }
    std::vector<glm::mat4> world;
    bool changed = false;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        Mesh& mesh = scene.meshes[m];
        bool deformable = false;
        for (const Primitive& p : mesh.primitives) deformable |= p.deformable();
        if (!deformable) continue;
        Mesh::PoseInputs in;
        const int node = poser[m];
        in.weights = morphWeights(scene, node, morphTargetCount(mesh));
        if (node >= 0 && scene.nodes[static_cast<size_t>(node)].skin >= 0) {
            if (world.empty()) world = scene.worldMatrices();
            in.joints = jointMatrices(scene, scene.nodes[static_cast<size_t>(node)].skin, node, world);
        }
        if (mesh.pose && *mesh.pose == in) continue;
        for (Primitive& p : mesh.primitives)
            if (p.deformable()) posePrimitive(p, in.weights, in.joints);
        mesh.pose = std::move(in);
        changed = true;
    }
    return changed;
}

} // namespace easel
