#!/usr/bin/env python3
"""Writes a small animated glTF for the farm test and the sequence benchmark: a ground plane, a cube that
turns (LINEAR rotation) and rises (CUBICSPLINE translation), and a camera that trucks (LINEAR). Frames at
24 fps; the animation lasts 4 s (frames 0-96)."""
import base64
import json
import math
import struct
import sys

out = sys.argv[1]
buf = bytearray()
views, accessors = [], []


def add(data, fmt, count, comp_type, typ, minmax=None):
    while len(buf) % 4:
        buf.append(0)
    off = len(buf)
    buf.extend(struct.pack("<%d%s" % (len(data), fmt), *data))
    views.append({"buffer": 0, "byteOffset": off, "byteLength": len(buf) - off})
    a = {"bufferView": len(views) - 1, "componentType": comp_type, "count": count, "type": typ}
    if minmax:
        a["min"], a["max"] = minmax
    accessors.append(a)
    return len(accessors) - 1


def box(sx, sy, sz):
    pos, nrm, idx = [], [], []
    faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]
    for n, u, v in faces:
        base = len(pos) // 3
        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [n[i] + a * u[i] + b * v[i] for i in range(3)]
            pos += [p[0] * sx, p[1] * sy, p[2] * sz]
            nrm += list(n)
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, idx


def mesh(sx, sy, sz):
    pos, nrm, idx = box(sx, sy, sz)
    n = len(pos) // 3
    lo = [min(pos[i::3]) for i in range(3)]
    hi = [max(pos[i::3]) for i in range(3)]
    p = add(pos, "f", n, 5126, "VEC3", (lo, hi))
    q = add(nrm, "f", n, 5126, "VEC3")
    i = add(idx, "H", len(idx), 5123, "SCALAR")
    return {"primitives": [{"attributes": {"POSITION": p, "NORMAL": q}, "indices": i, "material": 0}]}


meshes = [mesh(3.0, 0.05, 3.0), mesh(0.6, 0.6, 0.6)]
t = [0.0, 2.0, 4.0]
time = add(t, "f", 3, 5126, "SCALAR", ([0.0], [4.0]))
rot = []
for a in (0.0, math.pi * 0.75, math.pi * 1.5):
    rot += [0.0, math.sin(a / 2), 0.0, math.cos(a / 2)]
rot_out = add(rot, "f", 3, 5126, "VEC4")
# CUBICSPLINE: in-tangent, value, out-tangent per key.
lift = [0, 0, 0, 0, 0.6, 0, 0, 0.5, 0,
        0, 0, 0, 0, 1.6, 0, 0, 0, 0,
        0, -0.5, 0, 0, 0.6, 0, 0, 0, 0]
lift_out = add(lift, "f", 9, 5126, "VEC3")
cam_t = add([0.0, 4.0], "f", 2, 5126, "SCALAR", ([0.0], [4.0]))
cam_out = add([-1.5, 2.0, 7.0, 1.5, 2.0, 7.0], "f", 2, 5126, "VEC3")

doc = {
    "asset": {"version": "2.0", "generator": "easel tests/farm/make_animated_scene.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1, 2]}],
    "nodes": [
        {"name": "Ground", "mesh": 0},
        {"name": "Cube", "mesh": 1, "translation": [0, 0.6, 0]},
        {"name": "Camera", "camera": 0, "translation": [-1.5, 2.0, 7.0],
         "rotation": [-0.1305262, 0, 0, 0.9914449]},
    ],
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100.0}}],
    "materials": [{"name": "Paint", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.35, 0.25, 1.0],
                                                             "metallicFactor": 0.0}}],
    "meshes": meshes,
    "animations": [{
        "name": "shot",
        "samplers": [{"input": time, "output": rot_out, "interpolation": "LINEAR"},
                     {"input": time, "output": lift_out, "interpolation": "CUBICSPLINE"},
                     {"input": cam_t, "output": cam_out, "interpolation": "LINEAR"}],
        "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                     {"sampler": 1, "target": {"node": 1, "path": "translation"}},
                     {"sampler": 2, "target": {"node": 2, "path": "translation"}}],
    }],
    "accessors": accessors,
    "bufferViews": views,
    "buffers": [{"byteLength": len(buf),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(buf)).decode()}],
}
with open(out, "w") as f:
    json.dump(doc, f)
