#!/bin/bash
# A throwaway Slurm cluster on the loopback interface: munged with its own key and socket, slurmctld and
# slurmd as root from a config in a temporary folder (one node at 127.0.0.1, no accounting).
#   source slurm_loopback.sh; slurm_up DIR; ...; slurm_down
# Sets SLURM_CONF (clients find the cluster through it). Returns 77 (skip) when the binaries are absent or
# the caller is not root; 1 when the cluster does not come up (the daemons' logs are printed).

slurm_missing() {
  local b
  for b in munged slurmctld slurmd sbatch squeue scontrol scancel; do
    command -v "$b" >/dev/null 2>&1 || { [ -x "/usr/sbin/$b" ] || { echo "$b"; return 0; }; }
  done
  return 1
}

slurm_up() {
  SLURM_DIR="$1"
  local m
  if m=$(slurm_missing); then
    echo "SKIP: Slurm or munge is not installed ($m missing; bootstrap.sh installs slurm-wlm munge)"
    return 77
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "SKIP: the loopback Slurm cluster runs slurmd as root (run the test as root)"
    return 77
  fi
  export PATH="$PATH:/usr/sbin"
  mkdir -p "$SLURM_DIR"/{munge,state,spool,log}
  chmod 700 "$SLURM_DIR/munge"
  dd if=/dev/urandom of="$SLURM_DIR/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$SLURM_DIR/munge/munge.key"
  MUNGE_SOCKET="$SLURM_DIR/munge/munge.socket"
  munged --force --key-file="$SLURM_DIR/munge/munge.key" --socket="$MUNGE_SOCKET" \
    --pid-file="$SLURM_DIR/munge/munged.pid" --log-file="$SLURM_DIR/log/munged.log" \
    --seed-file="$SLURM_DIR/munge/munged.seed" || { cat "$SLURM_DIR/log/munged.log"; return 1; }

  # Ports of our own, chosen from the PID so that two runs side by side do not collide.
  local base=$((20000 + ($$ % 20000) * 2))
  local host
  host=$(hostname -s)
  cat >"$SLURM_DIR/slurm.conf" <<CONF
ClusterName=easeltest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/log/slurmctld.log
SlurmdLogFile=$SLURM_DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
KillWait=5
MinJobAge=600
InactiveLimit=0
NodeName=easel0 NodeAddr=127.0.0.1 NodeHostname=$host CPUs=1 State=UNKNOWN
PartitionName=easel Nodes=easel0 Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
  export SLURM_CONF="$SLURM_DIR/slurm.conf"
  slurmctld -f "$SLURM_CONF" -i || { cat "$SLURM_DIR/log/slurmctld.log"; return 1; }
  slurmd -f "$SLURM_CONF" -N easel0 || { cat "$SLURM_DIR/log/slurmd.log"; return 1; }
  local i
  for i in $(seq 1 60); do
    if sinfo --noheader --format=%t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then return 0; fi
    sleep 0.5
  done
  echo "the loopback cluster did not come up:"
  sinfo 2>&1
  tail -n 30 "$SLURM_DIR/log/slurmctld.log" "$SLURM_DIR/log/slurmd.log" "$SLURM_DIR/log/munged.log"
  return 1
}

slurm_down() {
  [ -n "${SLURM_DIR:-}" ] || return 0
  local f pid
  for f in slurmd.pid slurmctld.pid munge/munged.pid; do
    if [ -f "$SLURM_DIR/$f" ]; then
      pid=$(cat "$SLURM_DIR/$f")
      kill "$pid" 2>/dev/null
      for _ in $(seq 1 40); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
      kill -9 "$pid" 2>/dev/null
    fi
  done
}
