import json, struct, base64, copy, sys, os
# Writes the animated-scene reproducers of tests/data/regression/{gltf_json,glb}/animation-*: a triangle
# animated in translation, and one mutation per file of its sampler accessors and buffer views (wrapping
# counts and offsets, a count of 2^30, a zero-filled accessor larger than the file). Usage:
#   python3 tests/data/regression/make_animation_cases.py tests/data/regression
# A triangle node animated in translation (LINEAR, 2 keys).
pos = struct.pack('<9f', 0,0,0, 1,0,0, 0,1,0)
times = struct.pack('<2f', 0.0, 1.0)
trans = struct.pack('<6f', 0,0,0, 1,2,3)
blob = pos + times + trans
def doc():
    return {
      "asset": {"version": "2.0"},
      "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "buffers": [{"byteLength": len(blob)}],
      "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": 36},
        {"buffer": 0, "byteOffset": 36, "byteLength": 8},
        {"buffer": 0, "byteOffset": 44, "byteLength": 24}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
        {"bufferView": 1, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
        {"bufferView": 2, "componentType": 5126, "count": 2, "type": "VEC3"}],
      "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                      "samplers": [{"input": 1, "output": 2, "interpolation": "LINEAR"}]}]}
def gltf(d):
    d = copy.deepcopy(d)
    d["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    return json.dumps(d).encode()
def glb(d):
    j = json.dumps(d).encode(); j += b' ' * ((4 - len(j) % 4) % 4)
    b = blob + b'\0' * ((4 - len(blob) % 4) % 4)
    body = struct.pack('<II', len(j), 0x4E4F534A) + j + struct.pack('<II', len(b), 0x004E4942) + b
    return struct.pack('<III', 0x46546C67, 2, 12 + len(body)) + body
cases = {
  "animation-output-count-times-size-wraps": lambda d: d["accessors"][2].update(count=6148914691236517206),
  "animation-output-count-times-stride-wraps": lambda d: d["accessors"][2].update(count=(1 << 62) + 1),
  "animation-input-accessor-offset-wraps": lambda d: d["accessors"][1].update(byteOffset=(1 << 64) - 8),
  "animation-input-view-offset-near-2-63": lambda d: d["bufferViews"][1].update(byteOffset=(1 << 63) - 4),
  "animation-input-count-2-30": lambda d: d["accessors"][1].update(count=1 << 30),
  "animation-input-view-offset-wraps-before-buffer": lambda d: d["bufferViews"][1].update(byteOffset=(1 << 64) - 12, byteLength=20),
  "animation-output-past-accessor-end": lambda d: d["accessors"][2].update(byteOffset=4),
  "animation-output-without-view-huge": lambda d: d["accessors"][2].pop("bufferView"),
}
out = sys.argv[1]
os.makedirs(out + "/gltf_json", exist_ok=True); os.makedirs(out + "/glb", exist_ok=True)
open(out + "/gltf_json/animation-valid.gltf", "wb").write(gltf(doc()))
for name, edit in cases.items():
    d = doc(); edit(d)
    if name == "animation-output-without-view-huge": d["accessors"][2]["count"] = 1 << 27
    open(f"{out}/gltf_json/{name}.gltf", "wb").write(gltf(d))
    open(f"{out}/glb/{name}.glb", "wb").write(glb(d))
