#!/bin/bash
# The per-frame overhead of a sequence against the still render's frame time (docs/performance.md,
# "Sequences and the render farm"): for each easel binary given, in turn and ROUNDS times, the still's
# `easel bench --frames 20` median frameMs, then a 100-frame PNG sequence's steady state
# ((elapsed at the last frame - elapsed at the first) / (frames - 1), from --progress json).
# usage: bench_sequence.sh SCENE EASEL [EASEL...]   (ROUNDS=2 SIZE=960x540 FRAMES=1-100 by default)
set -euo pipefail
scene=$1
shift
rounds=${ROUNDS:-2}
size=${SIZE:-960x540}
frames=${FRAMES:-1-100}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for run in $(seq 1 "$rounds"); do
    for easel in "$@"; do
        still=$("$easel" bench "$scene" --size "$size" --frames 20 2>/dev/null |
            python3 -c "import json,sys; print('%.1f' % json.load(sys.stdin)['frameMs'])")
        rm -rf "$work/seq"
        "$easel" render "$scene" --frames "$frames" --size "$size" --quality none --progress json \
            --output "$work/seq/shot.####.png" >"$work/log.json" 2>/dev/null
        steady=$(python3 -c "
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1]) if l.startswith('{')]
fr = [e for e in ev if e['event'] == 'frame']
print('%.1f' % ((fr[-1]['elapsed'] - fr[0]['elapsed']) / (len(fr) - 1) * 1000))" "$work/log.json")
        bytes=$(du -sb "$work/seq" | cut -f1)
        echo "$easel run $run: still $still ms, sequence $steady ms/frame, ratio" \
            "$(python3 -c "print('%.3f' % ($steady / $still))"), frames $bytes bytes," \
            "load $(cut -d' ' -f1 /proc/loadavg)"
    done
done
