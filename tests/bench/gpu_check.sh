#!/usr/bin/env bash
# The GPU check (issue 16): a Release build, the benchmark scene (>= 288,800 triangles), then frames per
# second and per-pass GPU ms at 1920x1080 for the framework alone and every style the build has, as JSON
# (one object per style, in OUT/gpu_check.json) and a table. Meant to finish within five minutes on one GPU.
#
#   bash tests/bench/gpu_check.sh [OUT_DIR]        (default: build-release/gpu_check)
#
# The paper's figures for comparison (MNPR, GTX 1080, 1920x1080, 288,800 triangles): framework 250 fps,
# watercolor 100, oil 60, charcoal 70 (docs/performance.md, "GPU check").
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="$ROOT/build-release"
OUT="${1:-$BUILD/gpu_check}"
FRAMES="${GPU_CHECK_FRAMES:-60}"
SIZE="${GPU_CHECK_SIZE:-1920x1080}"   # overrides for a quick dry run of the script itself
PREBUILT="${GPU_CHECK_BUILD:-}"        # an existing build folder: skip the Release build
mkdir -p "$OUT"
start=$(date +%s)

launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [ -n "$PREBUILT" ]; then
  BUILD="$PREBUILT"
else
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > "$OUT/configure.log"
  cmake --build "$BUILD" -j"$(nproc)" --target easel easel_make_bench_scene > "$OUT/build.log"
  echo "built in $(( $(date +%s) - start )) s" >&2
fi

SCENE="$OUT/bench_scene.glb"
[ -f "$SCENE" ] || "$BUILD/tests/easel_make_bench_scene" "$SCENE" > /dev/null
EASEL="$BUILD/app/easel"

# Every style of this build, as `easel` itself lists them (the styles are never named here).
styles=$( ("$EASEL" bench --style '?' 2>&1 || true) | sed -n 's/.*(known: \(.*\)).*/\1/p' | tr -d ',')
[ -n "$styles" ] || { echo "gpu_check: could not list the styles" >&2; exit 1; }

echo "[" > "$OUT/gpu_check.json"
first=1
for style in $styles; do
  "$EASEL" bench "$SCENE" --style "$style" --size "$SIZE" --frames "$FRAMES" --quality none \
    > "$OUT/$style.json"
  [ $first = 1 ] || echo "," >> "$OUT/gpu_check.json"
  cat "$OUT/$style.json" >> "$OUT/gpu_check.json"
  first=0
done
echo "]" >> "$OUT/gpu_check.json"

python3 - "$OUT/gpu_check.json" << 'PY'
import json, sys
runs = json.load(open(sys.argv[1]))
print(f"renderer: {runs[0]['renderer']}; scene: {runs[0]['triangles']} triangles, {runs[0]['size'][0]}x{runs[0]['size'][1]}")
names = []
for r in runs:
    for p in r["passes"]:
        if p["name"] not in names:
            names.append(p["name"])
print("| pass | " + " | ".join(r["style"] for r in runs) + " |")
print("|---|" + "---|" * len(runs))
for n in names:
    cells = []
    for r in runs:
        m = [p for p in r["passes"] if p["name"] == n and p["enabled"]]
        cells.append(f"{m[0]['gpuMs']:.2f}" if m else "")
    print(f"| {n} | " + " | ".join(cells) + " |")
print("| **GPU ms** | " + " | ".join(f"{r['gpuMsTotal']:.2f}" for r in runs) + " |")
print("| **fps (GPU)** | " + " | ".join(f"{1000.0 / max(r['gpuMsTotal'], 1e-6):.0f}" for r in runs) + " |")
print("| frame ms (incl. CPU) | " + " | ".join(f"{r['frameMs']:.2f}" for r in runs) + " |")
print("| / framework, whole | " + " | ".join(f"{r.get('ratioWholeFrame', 1.0):.2f}" for r in runs) + " |")
print("| / framework, full-screen | " + " | ".join(f"{r.get('ratioFullscreen', 1.0):.2f}" for r in runs) + " |")
print("| target MiB | " + " | ".join(f"{r['targetBytes'] / 2**20:.1f}" for r in runs) + " |")
print("paper (GTX 1080): framework 250 fps, watercolor 100, oil 60, charcoal 70")
PY
echo "total $(( $(date +%s) - start )) s; JSON: $OUT/gpu_check.json" >&2
