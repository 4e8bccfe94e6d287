#!/bin/bash
# Farm overhead on loopback (docs/performance.md): the same frames rendered locally and through a Slurm
# job array on a throwaway loopback cluster. Usage: bench_farm.sh EASEL [FRAMES] [CHUNK] [SIZE]
set -u
EASEL="$1"
frames="${2:-1-24}"
chunk="${3:-8}"
size="${4:-480x270}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/slurm_loopback.sh"
work="$(mktemp -d /tmp/easel_farm_bench.XXXXXX)"
trap 'slurm_down; rm -rf "$work"' EXIT
slurm_up "$work/slurm" || exit $?
python3 "$here/make_animated_scene.py" "$work/shot.gltf"
t0=$(date +%s.%N)
"$EASEL" render "$work/shot.gltf" --frames "$frames" --size "$size" --output "$work/local/f.####.png" --progress none || exit 1
t1=$(date +%s.%N)
"$EASEL" farm submit "$work/shot.gltf" --frames "$frames" --chunk "$chunk" --size "$size" \
  --output "$work/farm/f.####.png" --job-dir "$work/job" >/dev/null || exit 1
until "$EASEL" farm status "$work/job" | grep -q "no task pending or running"; do sleep 0.2; done
t2=$(date +%s.%N)
"$EASEL" farm collect "$work/job" >/dev/null || exit 1
for f in "$work"/local/*.png; do cmp -s "$f" "$work/farm/$(basename "$f")" || { echo "differs: $f"; exit 1; }; done
awk -v l="$(awk "BEGIN{print $t1 - $t0}")" -v r="$(awk "BEGIN{print $t2 - $t1}")" -v f="$frames" -v c="$chunk" -v s="$size" \
  'BEGIN{printf "frames %s at %s, chunk %s: local %.2f s, farm %.2f s (submit to last frame; +%.0f %%), frames identical\n", f, s, c, l, r, (r / l - 1) * 100}'
