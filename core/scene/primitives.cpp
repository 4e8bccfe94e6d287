#include "scene/primitives.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace easel {
namespace {
constexpr float kPi = 3.14159265358979f;
}

Primitive makePrimitive(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                        const std::vector<glm::vec2>& uvs,
                        const std::vector<std::array<uint32_t, 3>>& triangles) {
    Primitive p;
    TriMesh& m = p.mesh;
    std::vector<TriMesh::VertexHandle> handles;
    handles.reserve(positions.size());
    auto addVertex = [&](uint32_t src) {
        auto vh = m.add_vertex(TriMesh::Point(positions[src].x, positions[src].y, positions[src].z));
        m.set_normal(vh, normals.size() > src
                             ? TriMesh::Normal(normals[src].x, normals[src].y, normals[src].z)
                             : TriMesh::Normal(0, 0, 0));
        m.set_texcoord2D(vh, uvs.size() > src ? TriMesh::TexCoord2D(uvs[src].x, uvs[src].y)
                                              : TriMesh::TexCoord2D(0, 0));
        m.set_color(vh, TriMesh::Color(1, 1, 1, 1));
        p.sourceVertex.push_back(src);
        return vh;
    };
    for (uint32_t i = 0; i < positions.size(); ++i) handles.push_back(addVertex(i));
    for (const auto& t : triangles) {
        if (t[0] >= positions.size() || t[1] >= positions.size() || t[2] >= positions.size()) continue;
        std::array<uint32_t, 3> omTri{};
        // A triangle that names a vertex twice never reaches add_face (OpenMesh asserts on it).
        const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
        auto f = repeated ? TriMesh::FaceHandle() : m.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
        if (!f.is_valid()) {
            // Non-manifold or repeated: give this face its own copies of the vertices so it is kept.
            auto a = addVertex(t[0]), b = addVertex(t[1]), c = addVertex(t[2]);
            f = m.add_face(a, b, c);
            omTri = {static_cast<uint32_t>(a.idx()), static_cast<uint32_t>(b.idx()),
                     static_cast<uint32_t>(c.idx())};
        } else {
            omTri = {static_cast<uint32_t>(handles[t[0]].idx()), static_cast<uint32_t>(handles[t[1]].idx()),
                     static_cast<uint32_t>(handles[t[2]].idx())};
        }
        p.sourceTriangles.push_back(t);
        p.triangles.push_back(omTri);
    }
    p.sourceVertexCount = static_cast<uint32_t>(positions.size());
    p.hasNormals = !normals.empty();
    p.hasTexcoords = !uvs.empty();
    if (normals.empty()) {
        m.request_face_normals();
        m.update_normals();
    }
    return p;
}

Primitive makeSphere(float radius, int segments, int rings) {
    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::vec2> uv;
    std::vector<std::array<uint32_t, 3>> tris;
    for (int r = 0; r <= rings; ++r) {
        float v = static_cast<float>(r) / static_cast<float>(rings);
        float phi = v * kPi;
        for (int s = 0; s <= segments; ++s) {
            float u = static_cast<float>(s) / static_cast<float>(segments);
            float th = u * 2.0f * kPi;
            glm::vec3 n(std::sin(phi) * std::cos(th), std::cos(phi), std::sin(phi) * std::sin(th));
            pos.push_back(n * radius);
            nrm.push_back(n);
            uv.emplace_back(u, v);
        }
    }
    auto idx = [&](int r, int s) { return static_cast<uint32_t>(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            if (r != 0) tris.push_back({idx(r, s), idx(r, s + 1), idx(r + 1, s)});
            if (r != rings - 1) tris.push_back({idx(r, s + 1), idx(r + 1, s + 1), idx(r + 1, s)});
        }
    return makePrimitive(pos, nrm, uv, tris);
}

Primitive makeBox(glm::vec3 size) {
    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::vec2> uv;
    std::vector<std::array<uint32_t, 3>> tris;
    glm::vec3 h = size * 0.5f;
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& n : axes) {
        glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        glm::vec3 v = glm::cross(n, u);
        auto base = static_cast<uint32_t>(pos.size());
        for (int i = 0; i < 4; ++i) {
            float a = (i == 1 || i == 2) ? 1.0f : -1.0f, b = (i >= 2) ? 1.0f : -1.0f;
            pos.push_back((n + u * a + v * b) * h);
            nrm.push_back(n);
            uv.emplace_back(a * 0.5f + 0.5f, b * 0.5f + 0.5f);
        }
        // Winding so that the face looks along n (counter-clockwise seen from outside).
        tris.push_back({base, base + 1, base + 2});
        tris.push_back({base, base + 2, base + 3});
    }
    return makePrimitive(pos, nrm, uv, tris);
}

Primitive makePlane(float width, float depth, int divisions) {
    divisions = std::max(divisions, 1);
    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::vec2> uv;
    std::vector<std::array<uint32_t, 3>> tris;
    for (int z = 0; z <= divisions; ++z)
        for (int x = 0; x <= divisions; ++x) {
            float u = static_cast<float>(x) / static_cast<float>(divisions),
                  v = static_cast<float>(z) / static_cast<float>(divisions);
            pos.emplace_back((u - 0.5f) * width, 0.0f, (v - 0.5f) * depth);
            nrm.emplace_back(0, 1, 0);
            uv.emplace_back(u, v);
        }
    auto idx = [&](int x, int z) { return static_cast<uint32_t>(z * (divisions + 1) + x); };
    for (int z = 0; z < divisions; ++z)
        for (int x = 0; x < divisions; ++x) {
            tris.push_back({idx(x, z), idx(x, z + 1), idx(x + 1, z)});
            tris.push_back({idx(x + 1, z), idx(x, z + 1), idx(x + 1, z + 1)});
        }
    return makePrimitive(pos, nrm, uv, tris);
}

Primitive makeTorus(float major, float minor, int segments, int sides) {
    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::vec2> uv;
    std::vector<std::array<uint32_t, 3>> tris;
    for (int i = 0; i <= segments; ++i) {
        float u = static_cast<float>(i) / static_cast<float>(segments), a = u * 2.0f * kPi;
        glm::vec3 c(std::cos(a) * major, 0.0f, std::sin(a) * major);
        for (int j = 0; j <= sides; ++j) {
            float v = static_cast<float>(j) / static_cast<float>(sides), b = v * 2.0f * kPi;
            glm::vec3 n(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
            pos.push_back(c + n * minor);
            nrm.push_back(n);
            uv.emplace_back(u, v);
        }
    }
    auto idx = [&](int i, int j) { return static_cast<uint32_t>(i * (sides + 1) + j); };
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < sides; ++j) {
            tris.push_back({idx(i, j), idx(i, j + 1), idx(i + 1, j)});
            tris.push_back({idx(i + 1, j), idx(i, j + 1), idx(i + 1, j + 1)});
        }
    return makePrimitive(pos, nrm, uv, tris);
}

Primitive makeCylinder(float radius, float height, int segments) {
    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::vec2> uv;
    std::vector<std::array<uint32_t, 3>> tris;
    float h = height * 0.5f;
    for (int i = 0; i <= segments; ++i) {
        float u = static_cast<float>(i) / static_cast<float>(segments), a = u * 2.0f * kPi;
        glm::vec3 n(std::cos(a), 0.0f, std::sin(a));
        pos.push_back(n * radius + glm::vec3(0, -h, 0));
        pos.push_back(n * radius + glm::vec3(0, h, 0));
        nrm.push_back(n);
        nrm.push_back(n);
        uv.emplace_back(u, 0.0f);
        uv.emplace_back(u, 1.0f);
    }
    for (int i = 0; i < segments; ++i) {
        auto b = static_cast<uint32_t>(i * 2);
        tris.push_back({b, b + 1, b + 2});
        tris.push_back({b + 2, b + 1, b + 3});
    }
    for (int cap = 0; cap < 2; ++cap) {
        float y = cap ? h : -h;
        glm::vec3 n(0, cap ? 1.0f : -1.0f, 0);
        auto centre = static_cast<uint32_t>(pos.size());
        pos.emplace_back(0, y, 0);
        nrm.push_back(n);
        uv.emplace_back(0.5f, 0.5f);
        auto ring = static_cast<uint32_t>(pos.size());
        for (int i = 0; i <= segments; ++i) {
            float a = static_cast<float>(i) / static_cast<float>(segments) * 2.0f * kPi;
            pos.emplace_back(std::cos(a) * radius, y, std::sin(a) * radius);
            nrm.push_back(n);
            uv.emplace_back(std::cos(a) * 0.5f + 0.5f, std::sin(a) * 0.5f + 0.5f);
        }
        for (uint32_t i = 0; i < static_cast<uint32_t>(segments); ++i) {
            if (cap)
                tris.push_back({centre, ring + i + 1, ring + i});
            else
                tris.push_back({centre, ring + i, ring + i + 1});
        }
    }
    return makePrimitive(pos, nrm, uv, tris);
}

int addObject(Scene& scene, const std::string& name, Primitive primitive, glm::vec3 colour,
              glm::vec3 translation, glm::vec3 scale) {
    Material mat;
    mat.name = name + "Material";
    mat.baseColorFactor = glm::vec4(colour, 1.0f);
    mat.metallicFactor = 0.0f;
    mat.roughnessFactor = 0.8f;
    scene.materials.push_back(mat);
    primitive.material = static_cast<int>(scene.materials.size()) - 1;
    Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(primitive));
    scene.meshes.push_back(std::move(mesh));
    Node node;
    node.name = name;
    node.mesh = static_cast<int>(scene.meshes.size()) - 1;
    node.transform.translation = translation;
    node.transform.scale = scale;
    scene.nodes.push_back(node);
    int index = static_cast<int>(scene.nodes.size()) - 1;
    scene.roots.push_back(index);
    return index;
}

int addProxy(Scene& scene, const std::string& name, Primitive primitive, glm::vec3 translation,
             glm::vec3 scale) {
    int node = addObject(scene, name, std::move(primitive), glm::vec3(1.0f), translation, scale);
    Material& mat = scene.materials[static_cast<size_t>(
        scene.meshes[static_cast<size_t>(scene.nodes[static_cast<size_t>(node)].mesh)]
            .primitives[0]
            .material)];
    mat = Material{};
    mat.name = name + "Proxy";
    mat.kind = MaterialKind::Proxy;
    return node;
}

std::optional<Primitive> makeProxyPrimitive(const std::string& shape) {
    if (shape == "sphere") return makeSphere(0.5f, 32, 16);
    if (shape == "box") return makeBox(glm::vec3(1.0f));
    if (shape == "plane") return makePlane(1.0f, 1.0f, 1);
    return std::nullopt;
}

int addLensProxy(Scene& scene, const ViewCamera& camera, int cameraNode, const std::string& name) {
    float zfar = camera.zfar > camera.znear ? camera.zfar : camera.znear * 1e6f;
    float distance = std::min(std::max(camera.znear, 1e-6f) * 2.0f, (camera.znear + zfar) * 0.5f);
    float aspect =
        static_cast<float>(std::max(camera.width, 1)) / static_cast<float>(std::max(camera.height, 1));
    float halfHeight =
        camera.orthographic ? camera.orthoHeight * 0.5f : distance * std::tan(camera.yfov * 0.5f);
    const float margin = 1.25f;
    glm::vec3 size(2.0f * halfHeight * aspect * margin, 1.0f, 2.0f * halfHeight * margin);
    // The plane's +Y normal faces the camera (view +Z), its X along the view's right, its Z along view down.
    glm::mat4 local(1.0f);
    local[0] = glm::vec4(1, 0, 0, 0);
    local[1] = glm::vec4(0, 0, 1, 0);
    local[2] = glm::vec4(0, -1, 0, 0);
    local[3] = glm::vec4(0, 0, -distance, 1);
    glm::mat4 inCamera = local * glm::scale(glm::mat4(1.0f), size);
    glm::mat4 camWorld = glm::inverse(camera.view);
    bool attach = cameraNode >= 0 && static_cast<size_t>(cameraNode) < scene.nodes.size() &&
                  scene.nodes[static_cast<size_t>(cameraNode)].camera >= 0;
    int node = addProxy(scene, name, makePlane(1.0f, 1.0f, 1), glm::vec3(0.0f));
    Node& n = scene.nodes[static_cast<size_t>(node)];
    n.transform.useMatrix = true;
    if (attach) {
        // Relative to the camera node: undo the camera node's own world scale/shear via its world matrix.
        glm::mat4 parentWorld = scene.worldMatrices()[static_cast<size_t>(cameraNode)];
        n.transform.matrix = glm::inverse(parentWorld) * camWorld * inCamera;
        scene.roots.erase(std::remove(scene.roots.begin(), scene.roots.end(), node), scene.roots.end());
        scene.nodes[static_cast<size_t>(cameraNode)].children.push_back(node);
    } else {
        n.transform.matrix = camWorld * inCamera;
    }
    Material& mat =
        scene
            .materials[static_cast<size_t>(scene.meshes[static_cast<size_t>(n.mesh)].primitives[0].material)];
    mat.painterly["feathering"] = 0.0; // uniform over the view
    mat.doubleSided = true;
    return node;
}

Scene makeDemoScene() {
    Scene s;
    s.name = "Easel demo";
    addObject(s, "Ground", makePlane(5.0f, 5.0f, 24), glm::vec3(0.82f, 0.78f, 0.68f), glm::vec3(0.0f));
    addObject(s, "Sphere", makeSphere(1.0f, 64, 32), glm::vec3(0.85f, 0.25f, 0.2f),
              glm::vec3(-1.6f, 1.0f, 0.3f));
    addObject(s, "Torus", makeTorus(0.9f, 0.35f), glm::vec3(0.2f, 0.45f, 0.8f), glm::vec3(1.5f, 0.35f, 0.9f));
    addObject(s, "Box", makeBox(glm::vec3(1.3f)), glm::vec3(0.95f, 0.75f, 0.2f),
              glm::vec3(0.6f, 0.65f, -1.6f));
    addObject(s, "Cylinder", makeCylinder(0.45f, 2.2f), glm::vec3(0.3f, 0.65f, 0.35f),
              glm::vec3(-0.4f, 1.1f, -2.4f));
    int sun = static_cast<int>(s.nodes.size());
    Light light;
    light.name = "Sun";
    light.type = LightType::Directional;
    light.intensity = 1.0f;
    s.lights.push_back(light);
    Node ln;
    ln.name = "Sun";
    ln.light = 0;
    // glTF lights shine along -Z of their node: tilt it down from the upper left front.
    ln.transform.rotation = glm::quat(glm::vec3(-0.9f, -0.6f, 0.0f));
    s.nodes.push_back(ln);
    s.roots.push_back(sun);
    return s;
}

namespace {

// A root node holding directional light `light`, shining along `direction` (glTF lights shine along -Z).
void addDirectionalLight(Scene& s, const std::string& name, glm::vec3 colour, float intensity,
                         glm::vec3 direction) {
    Light l;
    l.name = name;
    l.color = colour;
    l.intensity = intensity;
    l.castShadows = false;
    s.lights.push_back(l);
    Node n;
    n.name = name;
    n.light = static_cast<int>(s.lights.size()) - 1;
    n.transform.rotation = glm::quatLookAt(glm::normalize(direction), glm::vec3(0, 1, 0));
    s.nodes.push_back(n);
    s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
}

} // namespace

Scene makeMaterialPreviewScene(const Stylization& stylization, const Material& material) {
    Scene s;
    s.name = "Material preview";
    s.stylization = stylization;
    const glm::vec3 base(0.78f, 0.42f, 0.28f); // terracotta: hue, dilution and shade all read on it
    const bool white = glm::vec3(material.baseColorFactor) == glm::vec3(1.0f);
    const int sphere = addObject(s, "Sphere", makeSphere(1.0f, 64, 32), base, glm::vec3(0.0f));
    auto materialOfNode = [&s](int node) -> Material& {
        const Node& n = s.nodes[static_cast<size_t>(node)];
        return s.materials[static_cast<size_t>(s.meshes[static_cast<size_t>(n.mesh)].primitives[0].material)];
    };
    if (material.kind == MaterialKind::Proxy) {
        const int proxy = addProxy(s, "Proxy", makeSphere(1.0f, 64, 32), glm::vec3(0.0f), glm::vec3(1.08f));
        materialOfNode(proxy) = material;
    } else {
        Material& m = materialOfNode(sphere);
        m = material;
        if (white) m.baseColorFactor = glm::vec4(base, material.baseColorFactor.a);
    }
    addDirectionalLight(s, "Key", glm::vec3(1.0f, 0.96f, 0.9f), 1.0f, glm::vec3(0.55f, -0.6f, -0.6f));
    addDirectionalLight(s, "Rim", glm::vec3(0.7f, 0.8f, 1.0f), 0.55f, glm::vec3(-0.6f, -0.25f, 0.9f));
    Camera cam;
    cam.name = "Preview";
    cam.yfov = 0.62f;
    cam.znear = 0.1f;
    s.cameras.push_back(cam);
    Node cn;
    cn.name = "Preview";
    cn.camera = 0;
    cn.transform.translation = glm::vec3(0.0f, 0.35f, 3.4f);
    cn.transform.rotation = glm::quatLookAt(glm::normalize(-cn.transform.translation), glm::vec3(0, 1, 0));
    s.nodes.push_back(cn);
    s.roots.push_back(static_cast<int>(s.nodes.size()) - 1);
    return s;
}

} // namespace easel
