#!/usr/bin/env python3
"""Writes a skinned, morphed, multi-clip glTF with two cameras for the shot-control tests
(tests/ui/test_cli_delivery.cpp): a ground plane; an arm of two bones (a skin of two joints) whose upper bone
bends in clip "Wave" (0-1 s, 24 frames at 24 fps); a box with one morph target ("Swell") that swells and
rises in clip "Jump" (0-0.5 s); cameras "Front" (node FrontCam) and "Side" (node SideCam, looking along -X).
The file sets no Easel timeline, so a render's default range is the playing clip's.
Usage: make_shot_scene.py OUT.gltf"""
import base64
import json
import math
import struct
import sys

out = sys.argv[1]
buf = bytearray()
views, accessors = [], []


def add(data, fmt, count, comp_type, typ, minmax=None, target=None):
    while len(buf) % 4:
        buf.append(0)
    off = len(buf)
    buf.extend(struct.pack("<%d%s" % (len(data), fmt), *data))
    view = {"buffer": 0, "byteOffset": off, "byteLength": len(buf) - off}
    if target:
        view["target"] = target
    views.append(view)
    a = {"bufferView": len(views) - 1, "componentType": comp_type, "count": count, "type": typ}
    if minmax:
        a["min"], a["max"] = minmax
    accessors.append(a)
    return len(accessors) - 1


def box(x0, x1, y0, y1, z0, z1):
    """Positions, normals and indices of an axis-aligned box."""
    pos, nrm, idx = [], [], []
    c = [(x0, x1), (y0, y1), (z0, z1)]
    for axis in range(3):
        for side in (0, 1):
            n = [0.0, 0.0, 0.0]
            n[axis] = 1.0 if side else -1.0
            u, v = (axis + 1) % 3, (axis + 2) % 3
            base = len(pos) // 3
            corners = [(0, 0), (1, 0), (1, 1), (0, 1)] if side else [(0, 0), (0, 1), (1, 1), (1, 0)]
            for a, b in corners:
                p = [0.0, 0.0, 0.0]
                p[axis] = c[axis][side]
                p[u] = c[u][a]
                p[v] = c[v][b]
                pos += p
                nrm += n
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, idx


def bounds(pos):
    return [min(pos[i::3]) for i in range(3)], [max(pos[i::3]) for i in range(3)]


def prim(pos, nrm, idx, extra=None):
    n = len(pos) // 3
    attrs = {"POSITION": add(pos, "f", n, 5126, "VEC3", bounds(pos), 34962),
             "NORMAL": add(nrm, "f", n, 5126, "VEC3", None, 34962)}
    if extra:
        attrs.update(extra(n, pos))
    return {"attributes": attrs, "indices": add(idx, "H", len(idx), 5123, "SCALAR", None, 34963), "material": 0}


# Ground.
g = box(-4, 4, -0.05, 0, -4, 4)
ground = {"name": "Ground", "primitives": [prim(*g)]}

# The arm: a column 0..2 high; vertices above 1 follow joint 1 (the upper bone), the others joint 0.
a = box(-0.25, 0.25, 0, 2, -0.25, 0.25)


def skin_attrs(n, pos):
    joints, weights = [], []
    for i in range(n):
        upper = pos[i * 3 + 1] > 1.0
        joints += [1 if upper else 0, 0, 0, 0]
        weights += [1.0, 0.0, 0.0, 0.0]
    return {"JOINTS_0": add(joints, "B", n, 5121, "VEC4", None, 34962),
            "WEIGHTS_0": add(weights, "f", n, 5126, "VEC4", None, 34962)}


arm = {"name": "Arm", "primitives": [prim(*a, extra=skin_attrs)]}

# The morphed box: its one target moves every vertex outward by 30 %.
m = box(-0.5, 0.5, 0, 1, -0.5, 0.5)


def morph_prim():
    p = prim(*m)
    n = len(m[0]) // 3
    delta = []
    for i in range(n):
        x, y, z = m[0][i * 3:i * 3 + 3]
        delta += [x * 0.3, (y - 0.5) * 0.3, z * 0.3]
    p["targets"] = [{"POSITION": add(delta, "f", n, 5126, "VEC3", bounds(delta), 34962)}]
    return p


morphed = {"name": "Swelling", "primitives": [morph_prim()], "weights": [0.0],
           "extras": {"targetNames": ["Swell"]}}

# Inverse bind matrices: joint 0 at the origin, joint 1 at y = 1 (column-major).
ibm = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
       1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1]
ibm_acc = add(ibm, "f", 2, 5126, "MAT4")

# Clip "Wave": the upper bone bends 0 -> 80 degrees about Z over 1 s.
wave_t = add([0.0, 0.5, 1.0], "f", 3, 5126, "SCALAR", ([0.0], [1.0]))
rot = []
for deg in (0.0, 80.0, 0.0):
    h = math.radians(deg) / 2
    rot += [0.0, 0.0, math.sin(h), math.cos(h)]
wave_out = add(rot, "f", 3, 5126, "VEC4")
# Clip "Jump": the box rises and swells over 0.5 s.
jump_t = add([0.0, 0.5], "f", 2, 5126, "SCALAR", ([0.0], [0.5]))
jump_out = add([2.0, 0.0, 0.0, 2.0, 1.2, 0.0], "f", 2, 5126, "VEC3")
swell_out = add([0.0, 1.0], "f", 2, 5126, "SCALAR")

s = math.sqrt(0.5)
doc = {
    "asset": {"version": "2.0", "generator": "easel tests/data/make_shot_scene.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1, 4, 5, 6]}],
    "nodes": [
        {"name": "Ground", "mesh": 0},
        {"name": "ArmRoot", "translation": [-1.5, 0, 0], "children": [2, 3]},
        {"name": "ArmMesh", "mesh": 1, "skin": 0},
        {"name": "Shoulder", "children": [7]},
        {"name": "Swelling", "mesh": 2, "translation": [2.0, 0, 0]},
        {"name": "FrontCam", "camera": 0, "translation": [0, 1.5, 8.0]},
        {"name": "SideCam", "camera": 1, "translation": [8.0, 1.5, 0], "rotation": [0, s, 0, s]},
        {"name": "Elbow", "translation": [0, 1, 0]},
    ],
    "skins": [{"name": "ArmSkin", "joints": [3, 7], "inverseBindMatrices": ibm_acc, "skeleton": 3}],
    "cameras": [
        {"name": "Front", "type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100.0}},
        {"name": "Side", "type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100.0}},
    ],
    "materials": [{"name": "Paint", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.35, 0.25, 1.0],
                                                             "metallicFactor": 0.0}}],
    "meshes": [ground, arm, morphed],
    "animations": [
        {"name": "Wave",
         "samplers": [{"input": wave_t, "output": wave_out, "interpolation": "LINEAR"}],
         "channels": [{"sampler": 0, "target": {"node": 7, "path": "rotation"}}]},
        {"name": "Jump",
         "samplers": [{"input": jump_t, "output": jump_out, "interpolation": "LINEAR"},
                      {"input": jump_t, "output": swell_out, "interpolation": "LINEAR"}],
         "channels": [{"sampler": 0, "target": {"node": 4, "path": "translation"}},
                      {"sampler": 1, "target": {"node": 4, "path": "weights"}}]},
    ],
    "accessors": accessors,
    "bufferViews": views,
    "buffers": [{"byteLength": len(buf),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(buf)).decode()}],
}
with open(out, "w") as f:
    json.dump(doc, f)
