#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for tests and for trying
# `catchopt sweep --slurm` (docs/cluster.md). Runs as root without systemd:
# munged (as the munge user) with a key of its own, slurmctld and slurmd,
# all with their state, sockets, logs and ports under one folder.
#
#   scripts/slurm_local.sh start   # prints the line to eval: export SLURM_CONF=...
#   scripts/slurm_local.sh stop    # stops only the daemons start started, by pid
#
# CATCHOPT_SLURM_DIR (default /tmp/catchopt-slurm) holds everything;
# CATCHOPT_SLURM_PORT (default 16817; slurmd uses the next) keeps it apart
# from a system Slurm.
set -euo pipefail

state=${CATCHOPT_SLURM_DIR:-/tmp/catchopt-slurm}
port=${CATCHOPT_SLURM_PORT:-16817}
conf=$state/slurm.conf

die() { echo "slurm_local.sh: $*" >&2; exit 1; }

stop_daemons() {
  local name pid
  for name in slurmd slurmctld munged; do
    [ -f "$state/$name.started" ] || continue
    pid=$(cat "$state/$name.started")
    if kill -0 "$pid" 2>/dev/null; then
      kill "$pid"
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2>/dev/null && kill -9 "$pid"
    fi
    rm -f "$state/$name.started"
  done
}

write_conf() {
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  cat > "$conf" <<CONF
ClusterName=catchopt-local
SlurmctldHost=$host
SlurmUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$state/munge-socket/munge.socket
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/slurmd
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldTimeout=30
SlurmdTimeout=30
MinJobAge=300
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  [ "$(id -u)" -eq 0 ] || die "needs root (slurmctld, slurmd and munged are started directly, without systemd)"
  for program in munged mungekey slurmctld slurmd sinfo setpriv; do
    command -v "$program" >/dev/null || die "$program not found (apt-get install slurm-wlm munge)"
  done
  stop_daemons
  mkdir -p "$state/ctld" "$state/slurmd" "$state/munge"
  chmod 755 "$state"  # munged (not root) walks into it
  chown munge: "$state/munge"
  chmod 700 "$state/munge"
  # munged wants its socket's folder searchable by every user.
  mkdir -p "$state/munge-socket"
  chown munge: "$state/munge-socket"
  chmod 755 "$state/munge-socket"
  [ -f "$state/munge/munge.key" ] || setpriv --reuid=munge --regid=munge --init-groups mungekey --create --keyfile "$state/munge/munge.key"
  write_conf
  # Each daemon in the foreground (-F / -D) and in the background here, so
  # its pid is the one recorded and stop ends exactly that process.
  setpriv --reuid=munge --regid=munge --init-groups munged -F --socket "$state/munge-socket/munge.socket" \
      --key-file "$state/munge/munge.key" --pid-file "$state/munge/munged.pid" --log-file "$state/munge/munged.log" \
      --seed-file "$state/munge/munged.seed" < /dev/null > "$state/munged.out" 2>&1 &
  echo $! > "$state/munged.started"
  for _ in $(seq 50); do [ -S "$state/munge-socket/munge.socket" ] && break; sleep 0.1; done
  [ -S "$state/munge-socket/munge.socket" ] || die "munged did not start (see $state/munge/munged.log)"
  SLURM_CONF=$conf slurmctld -D -i -f "$conf" < /dev/null > "$state/slurmctld.out" 2>&1 &
  echo $! > "$state/slurmctld.started"
  SLURM_CONF=$conf slurmd -D -f "$conf" < /dev/null > "$state/slurmd.out" 2>&1 &
  echo $! > "$state/slurmd.started"
  for _ in $(seq 100); do
    if SLURM_CONF=$conf sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then
      echo "export SLURM_CONF=$conf"
      return 0
    fi
    sleep 0.2
  done
  tail -5 "$state/slurmctld.log" "$state/slurmd.log" >&2 || true
  stop_daemons
  die "the node did not come up within 20 s (logs in $state)"
}

case "${1:-}" in
  start) start ;;
  stop) stop_daemons ;;
  *) echo "usage: $0 start|stop" >&2; exit 2 ;;
esac
