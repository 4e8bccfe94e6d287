#!/usr/bin/env python3
"""Writes tests/data/gltf/extensions.gltf: a small valid glTF whose objects carry extensions Easel does not
interpret, to check that a load and a save keep them (tests/unit/test_gltf_extensions.cpp).

    python3 tests/data/gltf/make_extensions_gltf.py tests/data/gltf/extensions.gltf

One quad (POSITION, NORMAL, TANGENT, TEXCOORD_0), two materials and four textures over two embedded PNG images:
- material 0: KHR_materials_clearcoat (clearcoatTexture with KHR_texture_transform, clearcoatNormalTexture),
  KHR_materials_specular, KHR_materials_ior, a base colour texture whose reference carries
  KHR_texture_transform (read by Easel) and a vendor extension (kept);
- material 1: KHR_materials_transmission (required by the file) and KHR_materials_volume; its
  transmissionTexture (texture 3) is used by nothing else;
- KHR_materials_variants: the variants at the root, a mapping on the primitive (material indices);
- vendor extensions (EXT_easel_test_*) on the root, the scene, a node, the mesh, a camera and a texture.
Only the standard library is used; the output is deterministic.
"""
import base64
import json
import struct
import sys
import zlib


def png(width, height, rgb):
    """An 8-bit RGB PNG of one colour."""
    raw = b"".join(b"\x00" + bytes(rgb) * width for _ in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main(out):
    blob = bytearray()
    views = []

    def view(data, target=None):
        while len(blob) % 4:
            blob.append(0)
        v = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)}
        if target:
            v["target"] = target
        blob.extend(data)
        views.append(v)
        return len(views) - 1

    pos = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    nrm = [(0, 0, 1)] * 4
    uv = [(0, 1), (1, 1), (1, 0), (0, 0)]
    idx = [0, 1, 2, 0, 2, 3]
    accessors = [
        {"bufferView": view(b"".join(struct.pack("<3f", *p) for p in pos), 34962), "componentType": 5126,
         "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": view(b"".join(struct.pack("<3f", *n) for n in nrm), 34962), "componentType": 5126,
         "count": 4, "type": "VEC3"},
        {"bufferView": view(b"".join(struct.pack("<2f", *t) for t in uv), 34962), "componentType": 5126,
         "count": 4, "type": "VEC2"},
        {"bufferView": view(struct.pack("<6H", *idx), 34963), "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"bufferView": view(struct.pack("<4f", 1, 0, 0, 1) * 4, 34962), "componentType": 5126, "count": 4,
         "type": "VEC4"},
    ]
    images = [
        {"name": "red", "bufferView": view(png(2, 2, (255, 0, 0))), "mimeType": "image/png"},
        {"name": "grey", "bufferView": view(png(2, 2, (128, 128, 128))), "mimeType": "image/png"},
    ]
    transform = {"KHR_texture_transform": {"offset": [0.25, 0.5], "scale": [2, 2], "rotation": 0.5}}
    doc = {
        "asset": {"version": "2.0", "generator": "Easel tests/data/gltf/make_extensions_gltf.py"},
        "extensionsUsed": sorted([
            "KHR_materials_clearcoat", "KHR_materials_specular", "KHR_materials_ior", "KHR_materials_transmission",
            "KHR_materials_volume", "KHR_materials_variants", "KHR_texture_transform", "EXT_easel_test_root",
            "EXT_easel_test_scene", "EXT_easel_test_node", "EXT_easel_test_mesh", "EXT_easel_test_camera",
            "EXT_easel_test_texture", "EXT_easel_test_uv"]),
        "extensionsRequired": ["KHR_materials_transmission"],
        "extensions": {
            "KHR_materials_variants": {"variants": [{"name": "glossy"}, {"name": "glass"}]},
            "EXT_easel_test_root": {"note": "kept at the root", "list": [1, 2, 3]},
        },
        "scene": 0,
        "scenes": [{"name": "Extensions", "nodes": [0, 1],
                    "extensions": {"EXT_easel_test_scene": {"layer": "hero"}}}],
        "nodes": [
            {"name": "Quad", "mesh": 0, "extensions": {"EXT_easel_test_node": {"tag": "quad", "weight": 0.5}}},
            {"name": "Camera", "camera": 0, "translation": [0.5, 0.5, 3]},
        ],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100},
                     "extensions": {"EXT_easel_test_camera": {"lens": "35mm"}}}],
        "meshes": [{
            "name": "Quad",
            "extensions": {"EXT_easel_test_mesh": {"lod": 0}},
            "primitives": [{
                "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TANGENT": 4}, "indices": 3, "material": 0,
                "extensions": {"KHR_materials_variants": {"mappings": [
                    {"material": 0, "variants": [0]}, {"material": 1, "variants": [1]}]}},
            }],
        }],
        "materials": [
            {
                "name": "coated",
                "pbrMetallicRoughness": {
                    "baseColorTexture": {"index": 0, "extensions": dict(
                        transform, EXT_easel_test_uv={"channel": "red"})},
                    "metallicFactor": 0.0, "roughnessFactor": 0.5,
                },
                "extensions": {
                    "KHR_materials_clearcoat": {
                        "clearcoatFactor": 1.0, "clearcoatRoughnessFactor": 0.1,
                        "clearcoatTexture": {"index": 1, "extensions": transform},
                        "clearcoatNormalTexture": {"index": 2, "scale": 0.5},
                    },
                    "KHR_materials_specular": {"specularFactor": 0.5, "specularColorFactor": [1, 0.9, 0.8],
                                               "specularColorTexture": {"index": 1}},
                    "KHR_materials_ior": {"ior": 1.4},
                },
            },
            {
                "name": "glass",
                "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.95, 1.0, 1.0], "metallicFactor": 0.0},
                "extensions": {
                    "KHR_materials_transmission": {"transmissionFactor": 0.8, "transmissionTexture": {"index": 3}},
                    "KHR_materials_volume": {"thicknessFactor": 0.1, "attenuationColor": [1, 0.9, 0.9]},
                },
            },
        ],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}],
        "textures": [
            {"name": "base", "source": 0, "sampler": 0},
            {"name": "coat", "source": 1, "sampler": 0},
            {"name": "coatNormal", "source": 1},
            {"name": "transmission", "source": 0, "extensions": {"EXT_easel_test_texture": {"channel": "r"}}},
        ],
        "images": images,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
    }
    with open(out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "extensions.gltf")
