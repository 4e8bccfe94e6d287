#include "edit/gizmo.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace easel {
namespace {

bool finite(glm::vec2 v) {
    return std::isfinite(v.x) && std::isfinite(v.y);
}
bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The parent's world matrix (identity for a root).
glm::mat4 parentWorld(const Scene& scene, int node, const std::vector<glm::mat4>& world) {
    for (size_t p = 0; p < scene.nodes.size(); ++p)
        for (int c : scene.nodes[p].children)
            if (c == node) return world[p];
    return glm::mat4(1.0f);
}

// A TRS copy of a transform (a glTF matrix is decomposed; the drag then edits TRS).
Transform asTrs(const Transform& t) {
    if (!t.useMatrix) return t;
    Transform r;
    glm::vec3 skew;
    glm::vec4 perspective;
    glm::quat q;
    if (glm::decompose(t.matrix, r.scale, q, r.translation, skew, perspective))
        r.rotation = glm::normalize(q);
    if (!finite(r.translation) || !finite(r.scale)) return t;
    return r;
}

glm::vec2 toPixels(const ViewCamera& cam, glm::vec2 uv) {
    return {uv.x * static_cast<float>(cam.width), uv.y * static_cast<float>(cam.height)};
}

float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    glm::vec2 ab = b - a;
    float len2 = glm::dot(ab, ab);
    float t = len2 > 1e-12f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

// Parameter along the line origin + t * axis of the point nearest the ray; nullopt when they are parallel.
std::optional<float> lineParam(glm::vec3 origin, glm::vec3 axis, const Ray& ray) {
    glm::vec3 w0 = origin - ray.origin;
    float b = glm::dot(axis, ray.direction), d = glm::dot(axis, w0), e = glm::dot(ray.direction, w0);
    float denom = 1.0f - b * b;
    if (!(denom > 1e-6f)) return std::nullopt;
    float t = (b * e - d) / denom;
    return std::isfinite(t) ? std::optional<float>(t) : std::nullopt;
}

// Where a ray meets the plane through `origin` with normal `n`.
std::optional<glm::vec3> planeHit(glm::vec3 origin, glm::vec3 n, const Ray& ray) {
    float denom = glm::dot(n, ray.direction);
    if (std::abs(denom) < 1e-6f) return std::nullopt;
    float s = glm::dot(origin - ray.origin, n) / denom;
    glm::vec3 p = ray.origin + s * ray.direction;
    return finite(p) ? std::optional<glm::vec3>(p) : std::nullopt;
}

bool sameTransform(const Transform& a, const Transform& b) {
    return a.useMatrix == b.useMatrix && a.translation == b.translation && a.rotation == b.rotation &&
           a.scale == b.scale && (!a.useMatrix || a.matrix == b.matrix);
}

glm::quat parentRotation(const glm::mat4& parent) {
    glm::mat3 m(parent);
    for (int i = 0; i < 3; ++i) {
        float l = glm::length(m[i]);
        m[i] = l > 1e-20f ? m[i] / l : glm::vec3(i == 0, i == 1, i == 2);
    }
    glm::quat q = glm::quat_cast(m);
    float l = glm::length(q);
    return l > 1e-6f && std::isfinite(l) ? q / l : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

} // namespace

const char* gizmoModeName(GizmoMode m) {
    switch (m) {
    case GizmoMode::Select:
        return "Select";
    case GizmoMode::Move:
        return "Move";
    case GizmoMode::Rotate:
        return "Rotate";
    case GizmoMode::Scale:
        return "Scale";
    }
    return "Select";
}

int TransformGizmo::targetNode(const Editor& editor) const {
    if (mode == GizmoMode::Select || editor.selection().empty()) return -1;
    int n = editor.selection().back();
    return n >= 0 && static_cast<size_t>(n) < editor.scene().nodes.size() ? n : -1;
}

std::vector<int> TransformGizmo::targetNodes(const Editor& editor) const {
    if (mode == GizmoMode::Select) return {};
    const Scene& scene = editor.scene();
    const auto& sel = editor.selection(); // sorted
    std::vector<int> parent(scene.nodes.size(), -1);
    for (size_t p = 0; p < scene.nodes.size(); ++p)
        for (int c : scene.nodes[p].children)
            if (c >= 0 && static_cast<size_t>(c) < parent.size())
                parent[static_cast<size_t>(c)] = static_cast<int>(p);
    std::vector<int> out;
    for (int n : sel) {
        if (n < 0 || static_cast<size_t>(n) >= scene.nodes.size()) continue;
        bool under = false;
        for (int p = parent[static_cast<size_t>(n)], depth = 0; p >= 0 && depth < 1024 && !under;
             p = parent[static_cast<size_t>(p)], ++depth)
            under = std::binary_search(sel.begin(), sel.end(), p);
        if (!under) out.push_back(n);
    }
    return out;
}

std::optional<GizmoGeometry> TransformGizmo::geometry(const Scene& scene, const std::vector<int>& nodes,
                                                      const ViewCamera& camera) const {
    if (nodes.empty()) return std::nullopt;
    for (int n : nodes)
        if (n < 0 || static_cast<size_t>(n) >= scene.nodes.size()) return std::nullopt;
    std::vector<glm::mat4> world = scene.worldMatrices();
    GizmoGeometry g;
    g.origin = glm::vec3(0.0f);
    for (int n : nodes)
        g.origin += glm::vec3(world[static_cast<size_t>(n)][3]) / static_cast<float>(nodes.size());
    if (!finite(g.origin)) return std::nullopt;
    auto p = camera.project(g.origin);
    if (!p) return std::nullopt;
    const glm::mat4& m = world[static_cast<size_t>(nodes.front())];
    for (int i = 0; i < 3; ++i) {
        glm::vec3 a(i == 0, i == 1, i == 2);
        if (mode == GizmoMode::Scale && nodes.size() == 1) {
            glm::vec3 local(m[i]);
            float l = glm::length(local);
            if (l > 1e-20f && finite(local)) a = local / l;
        }
        g.axes[i] = a;
    }
    g.length = camera.pixelsToWorld(kHandlePixels, p->z);
    if (!(g.length > 0.0f) || !std::isfinite(g.length)) return std::nullopt;
    return g;
}

GizmoHandle TransformGizmo::hit(const Scene& scene, const std::vector<int>& nodes, const ViewCamera& camera,
                                glm::vec2 uv) const {
    if (mode == GizmoMode::Select || !finite(uv)) return GizmoHandle::None;
    auto g = geometry(scene, nodes, camera);
    if (!g) return GizmoHandle::None;
    auto o = camera.project(g->origin);
    if (!o) return GizmoHandle::None;
    const glm::vec2 mouse = toPixels(camera, uv), centre = toPixels(camera, glm::vec2(*o));
    if (mode != GizmoMode::Rotate && std::abs(mouse.x - centre.x) <= kCentrePixels &&
        std::abs(mouse.y - centre.y) <= kCentrePixels)
        return GizmoHandle::Centre;
    GizmoHandle best = GizmoHandle::None;
    float bestD = kPickPixels;
    for (int i = 0; i < 3; ++i) {
        float d = std::numeric_limits<float>::max();
        if (mode == GizmoMode::Rotate) {
            // The ring around axis i: a polyline of its projected points.
            glm::vec3 u = std::abs(g->axes[i].x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            glm::vec3 e1 = glm::normalize(glm::cross(g->axes[i], u)), e2 = glm::cross(g->axes[i], e1);
            std::optional<glm::vec2> prev;
            for (int k = 0; k <= 64; ++k) {
                float a = 6.2831853f * static_cast<float>(k) / 64.0f;
                auto q = camera.project(g->origin + g->length * (std::cos(a) * e1 + std::sin(a) * e2));
                std::optional<glm::vec2> cur;
                if (q) cur = toPixels(camera, glm::vec2(*q));
                if (prev && cur) d = std::min(d, segmentDistance(mouse, *prev, *cur));
                prev = cur;
            }
        } else {
            auto tip = camera.project(g->origin + g->length * g->axes[i]);
            if (tip) d = segmentDistance(mouse, centre, toPixels(camera, glm::vec2(*tip)));
        }
        if (d < bestD) bestD = d, best = static_cast<GizmoHandle>(static_cast<int>(GizmoHandle::X) + i);
    }
    return best;
}

Transform TransformGizmo::dragged(const Scene& scene, int node, const ViewCamera& camera, GizmoHandle handle,
                                  glm::vec2 fromUv, glm::vec2 toUv) const {
    if (node < 0 || static_cast<size_t>(node) >= scene.nodes.size()) return {};
    return dragged(scene, std::vector<int>{node}, camera, handle, fromUv, toUv).front();
}

std::vector<Transform> TransformGizmo::dragged(const Scene& scene, const std::vector<int>& nodes,
                                               const ViewCamera& camera, GizmoHandle handle, glm::vec2 fromUv,
                                               glm::vec2 toUv) const {
    std::vector<Transform> out;
    for (int n : nodes) {
        if (n < 0 || static_cast<size_t>(n) >= scene.nodes.size()) return {};
        out.push_back(scene.nodes[static_cast<size_t>(n)].transform);
    }
    auto g = geometry(scene, nodes, camera);
    if (!g || handle == GizmoHandle::None || !finite(fromUv) || !finite(toUv)) return out;
    const std::vector<glm::mat4> world = scene.worldMatrices();
    const Ray r0 = camera.rayThrough(fromUv), r1 = camera.rayThrough(toUv);
    const int axis =
        handle == GizmoHandle::Centre ? -1 : static_cast<int>(handle) - static_cast<int>(GizmoHandle::X);
    const float limit = 1e4f * g->length; // a ray nearly parallel to the axis must not fling the node away

    // What the drag does in world space, about the pivot g->origin: a displacement, a turn, or a scale.
    glm::vec3 delta(0.0f);
    glm::quat turn(1.0f, 0.0f, 0.0f, 0.0f);
    float factor = 1.0f;
    if (mode == GizmoMode::Move) {
        if (axis >= 0) {
            auto t0 = lineParam(g->origin, g->axes[axis], r0), t1 = lineParam(g->origin, g->axes[axis], r1);
            if (!t0 || !t1) return out;
            delta = std::clamp(*t1 - *t0, -limit, limit) * g->axes[axis];
        } else {
            auto p0 = planeHit(g->origin, camera.forward(), r0),
                 p1 = planeHit(g->origin, camera.forward(), r1);
            if (!p0 || !p1) return out;
            delta = *p1 - *p0;
            float l = glm::length(delta);
            if (l > limit) delta *= limit / l;
        }
    } else if (mode == GizmoMode::Rotate) {
        if (axis < 0) return out;
        auto o = camera.project(g->origin);
        if (!o) return out;
        glm::vec2 c = toPixels(camera, glm::vec2(*o)), a0 = toPixels(camera, fromUv) - c,
                  a1 = toPixels(camera, toUv) - c;
        if (glm::length(a0) < 1.0f || glm::length(a1) < 1.0f) return out;
        // Screen y points down: a counter-clockwise turn on screen turns about the axis toward the viewer.
        float angle = std::atan2(-a1.y, a1.x) - std::atan2(-a0.y, a0.x);
        if (glm::dot(g->axes[axis], -camera.forward()) < 0.0f) angle = -angle;
        turn = glm::angleAxis(angle, g->axes[axis]);
    } else if (mode == GizmoMode::Scale) {
        constexpr float kMin = 1e-4f, kMax = 1e4f;
        if (axis >= 0) {
            auto t0 = lineParam(g->origin, g->axes[axis], r0), t1 = lineParam(g->origin, g->axes[axis], r1);
            if (!t0 || !t1 || std::abs(*t0) < 1e-3f * g->length) return out;
            factor = std::clamp(*t1 / *t0, kMin, kMax);
        } else {
            float dx = (toUv.x - fromUv.x) * static_cast<float>(camera.width);
            factor = std::clamp(1.0f + dx / kHandlePixels, kMin, kMax);
        }
    }

    for (size_t i = 0; i < nodes.size(); ++i) {
        const int node = nodes[i];
        const Transform original = out[i];
        Transform t = asTrs(original);
        const glm::mat4 parent = parentWorld(scene, node, world);
        const glm::vec3 at(world[static_cast<size_t>(node)][3]);
        // The node's new world origin about the pivot.
        glm::vec3 moved = at + delta;
        if (mode == GizmoMode::Rotate) moved = g->origin + turn * (at - g->origin);
        if (mode == GizmoMode::Scale) {
            glm::vec3 off = at - g->origin;
            if (axis >= 0)
                off += (factor - 1.0f) * glm::dot(off, g->axes[axis]) * g->axes[axis];
            else
                off *= factor;
            moved = g->origin + off;
        }
        // A world displacement in the parent's space.
        glm::mat3 lin(parent);
        glm::vec3 d = moved - at;
        glm::vec3 local = std::abs(glm::determinant(lin)) > 1e-30f ? glm::inverse(lin) * d : d;
        if (!finite(local)) continue;
        t.translation += local;
        if (mode == GizmoMode::Rotate) {
            glm::quat pr = parentRotation(parent);
            glm::quat r = glm::inverse(pr) * turn * pr * t.rotation;
            float l = glm::length(r);
            if (!(l > 1e-6f) || !std::isfinite(l)) continue;
            t.rotation = r / l;
        } else if (mode == GizmoMode::Scale) {
            if (axis >= 0)
                t.scale[axis] *= factor;
            else
                t.scale *= factor;
            if (!finite(t.scale)) continue;
        }
        out[i] = t;
    }
    return out;
}

bool TransformGizmo::valid(const Scene& scene) const {
    for (int n : nodes_)
        if (n < 0 || static_cast<size_t>(n) >= scene.nodes.size()) return false;
    return !nodes_.empty();
}

bool TransformGizmo::feed(Editor& editor, const ViewCamera& camera, const std::vector<PointerEvent>& events,
                          bool mayStart) {
    bool used = false;
    Scene& scene = editor.scene();
    if (dragging() && !valid(scene)) reset();
    for (const PointerEvent& e : events) {
        switch (e.kind) {
        case PointerEvent::Kind::Press: {
            if (dragging() || !mayStart) break;
            std::vector<int> nodes = targetNodes(editor);
            GizmoHandle h = hit(scene, nodes, camera, e.uv);
            if (h == GizmoHandle::None) break;
            handle_ = h;
            nodes_ = nodes;
            start_.clear();
            for (int n : nodes) start_.push_back(scene.nodes[static_cast<size_t>(n)].transform);
            startUv_ = e.uv;
            used = true;
            break;
        }
        case PointerEvent::Kind::Move:
        case PointerEvent::Kind::Release: {
            if (!dragging()) break;
            used = true;
            // Every motion is measured from the press, against the transforms from before the drag.
            for (size_t i = 0; i < nodes_.size(); ++i)
                scene.nodes[static_cast<size_t>(nodes_[i])].transform = start_[i];
            std::vector<Transform> next = dragged(scene, nodes_, camera, handle_, startUv_, e.uv);
            editor.changes().markTransforms();
            if (e.kind == PointerEvent::Kind::Move) {
                for (size_t i = 0; i < nodes_.size() && i < next.size(); ++i)
                    scene.nodes[static_cast<size_t>(nodes_[i])].transform = next[i];
            } else {
                std::vector<std::pair<int, Transform>> edits;
                for (size_t i = 0; i < nodes_.size() && i < next.size(); ++i)
                    if (!sameTransform(next[i], start_[i])) edits.emplace_back(nodes_[i], next[i]);
                if (!edits.empty()) editor.setTransforms(edits, std::string(gizmoModeName(mode))); // one step
                reset();
            }
            break;
        }
        }
    }
    return used;
}

void TransformGizmo::cancel(Editor& editor) {
    if (!dragging()) return;
    Scene& scene = editor.scene();
    if (valid(scene)) {
        for (size_t i = 0; i < nodes_.size(); ++i)
            scene.nodes[static_cast<size_t>(nodes_[i])].transform = start_[i];
        editor.changes().markTransforms();
    }
    reset();
}

} // namespace easel
