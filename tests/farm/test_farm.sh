#!/bin/bash
# The render farm end to end on a throwaway loopback Slurm cluster (slurm_loopback.sh): a job array renders
# an animated sequence in chunks; the frames equal a local render bit for bit; a cancelled task's frames
# and a broken frame are found missing by `easel farm collect`, resubmitted, and then complete; `easel farm
# status` reports a cancelled task and a task killed with SIGKILL, with their exit and log.
# Usage: test_farm.sh EASEL. Exit 77 = skipped (no Slurm/munge, or not root).
set -u
EASEL="$1"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/slurm_loopback.sh"
work="$(mktemp -d /tmp/easel_farm.XXXXXX)"
cleanup() {
  slurm_down
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in "$work"/job*/*.log "$SLURM_DIR"/log/slurmctld.log; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
  done
  exit 1
}

slurm_up "$work/slurm"
rc=$?
[ $rc -eq 0 ] || exit $rc

python3 "$here/make_animated_scene.py" "$work/shot.gltf" || fail "cannot write the test scene"
opts=(--size 96x54)
frames=1-8

# Waits until none of the jobs in the manifest has a task pending or running.
wait_job() {
  local i
  for i in $(seq 1 600); do
    "$EASEL" farm status "$1" >"$work/status.txt" 2>&1 || fail "farm status failed: $(cat "$work/status.txt")"
    grep -q "no task pending or running" "$work/status.txt" && return 0
    sleep 0.5
  done
  fail "the job did not finish: $(cat "$work/status.txt")"
}

same_frames() { # DIR_A DIR_B: every frame byte-identical
  local f n=0
  for f in "$1"/f.*.png; do
    cmp -s "$f" "$2/$(basename "$f")" || fail "$(basename "$f") differs between $1 and $2"
    n=$((n + 1))
  done
  [ $n -eq 8 ] || fail "expected 8 frames in $1, found $n"
}

# Local reference render, timed.
t0=$(date +%s.%N)
"$EASEL" render "$work/shot.gltf" --frames $frames --output "$work/local/f.####.png" "${opts[@]}" --progress none \
  || fail "local render failed"
t1=$(date +%s.%N)

# 1. The farm: 8 frames in chunks of 3 (tasks: 1-3, 4-6, 7-8).
"$EASEL" farm submit "$work/shot.gltf" --frames $frames --chunk 3 --output "$work/farm/f.####.png" \
  --job-dir "$work/job1" "${opts[@]}" >"$work/submit.txt" 2>&1 || fail "farm submit: $(cat "$work/submit.txt")"
grep -q "in 3 array tasks" "$work/submit.txt" || fail "unexpected submit output: $(cat "$work/submit.txt")"
grep -q -- "--array=0-2" "$work/job1/easel_farm_submit.sh" || fail "the job script is not a 3-task array"
wait_job "$work/job1"
t2=$(date +%s.%N)
"$EASEL" farm collect "$work/job1" >"$work/collect.txt" 2>&1 || fail "collect: $(cat "$work/collect.txt")"
grep -q "all 8 frames" "$work/collect.txt" || fail "collect: $(cat "$work/collect.txt")"
same_frames "$work/local" "$work/farm"
# The frames move: the first and last differ.
cmp -s "$work/farm/f.0001.png" "$work/farm/f.0008.png" && fail "frames 1 and 8 are identical (no animation?)"
echo "local: $(awk "BEGIN{print $t1 - $t0}") s; farm (submit to last frame): $(awk "BEGIN{print $t2 - $t1}") s for 8 frames"

# 2. A cancelled task and a broken frame: submit held, cancel task 1 (frames 4-6), release the rest.
"$EASEL" farm submit "$work/shot.gltf" --frames $frames --chunk 3 --output "$work/farm2/f.####.png" \
  --job-dir "$work/job2" --sbatch-arg --hold "${opts[@]}" >"$work/submit2.txt" 2>&1 \
  || fail "farm submit (held): $(cat "$work/submit2.txt")"
job=$(sed -n 's/^submitted job \([0-9]*\):.*/\1/p' "$work/submit2.txt")
[ -n "$job" ] || fail "no job id in: $(cat "$work/submit2.txt")"
scancel "${job}_1" || fail "scancel ${job}_1"
scontrol release "$job" || fail "scontrol release $job"
wait_job "$work/job2"
# farm status names the cancelled task (it never started: Slurm keeps no record of it, Easel infers it).
"$EASEL" farm status "$work/job2" >"$work/status2.txt" 2>&1 || fail "farm status: $(cat "$work/status2.txt")"
grep -q "task ${job}_1 CANCELLED (never started), log (none)" "$work/status2.txt" \
  || fail "status should report the cancelled task: $(cat "$work/status2.txt")"
echo "broken" >"$work/farm2/f.0002.png"
"$EASEL" farm collect "$work/job2" >"$work/collect2.txt" 2>&1
rc=$?
[ $rc -eq 3 ] || fail "collect should report missing frames (exit 3), got $rc: $(cat "$work/collect2.txt")"
grep -q "missing or invalid: 4 of 8 frames: 2, 4-6" "$work/collect2.txt" || fail "collect: $(cat "$work/collect2.txt")"
"$EASEL" farm collect "$work/job2" --resubmit >"$work/resubmit.txt" 2>&1 || fail "resubmit: $(cat "$work/resubmit.txt")"
grep -q "resubmitted 4 frames" "$work/resubmit.txt" || fail "resubmit: $(cat "$work/resubmit.txt")"
grep -q -- "--array=0-1" "$work/job2/easel_farm_resubmit1.sh" || fail "the resubmission should be 2 tasks (2, 4-6)"
# The resubmission keeps the job's sbatch arguments (--hold included here): release it.
job3=$(sed -n 's/.* as job \([0-9]*\) .*/\1/p' "$work/resubmit.txt")
[ -n "$job3" ] || fail "no job id in: $(cat "$work/resubmit.txt")"
scontrol release "$job3" || fail "scontrol release $job3"
wait_job "$work/job2"
"$EASEL" farm collect "$work/job2" >"$work/collect3.txt" 2>&1 || fail "collect after resubmit: $(cat "$work/collect3.txt")"
same_frames "$work/local" "$work/farm2"

# 3. A task killed while it renders (kill -9, as a crash or the OOM killer would): Slurm records FAILED, and
# farm status says so with the signal and the task's log.
"$EASEL" farm submit "$work/shot.gltf" --frames 1-60 --chunk 60 --output "$work/farm3/f.####.png" \
  --job-dir "$work/job3" --size 320x180 >"$work/submit3.txt" 2>&1 || fail "farm submit: $(cat "$work/submit3.txt")"
job=$(sed -n 's/^submitted job \([0-9]*\):.*/\1/p' "$work/submit3.txt")
[ -n "$job" ] || fail "no job id in: $(cat "$work/submit3.txt")"
for i in $(seq 1 600); do
  ls "$work/farm3"/f.*.png >/dev/null 2>&1 && break
  sleep 0.2
done
pkill -9 -f "farm3/f.####.png" || fail "no running task to kill"
wait_job "$work/job3"
"$EASEL" farm status "$work/job3" >"$work/status3.txt" 2>&1 || fail "farm status: $(cat "$work/status3.txt")"
grep -q "task ${job}_0 FAILED (killed by signal 9), log $work/job3/easel_farm_submit_${job}_0.log" \
  "$work/status3.txt" || fail "status should report the killed task: $(cat "$work/status3.txt")"
grep -q "1 task(s) failed or were cancelled" "$work/status3.txt" || fail "status: $(cat "$work/status3.txt")"
echo "PASS"
