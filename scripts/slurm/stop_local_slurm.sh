#!/usr/bin/env bash
# stop_local_slurm.sh: stop the local SLURM cluster that start_local_slurm.sh started, and nothing else.
#
# It reads the PIDs that start_local_slurm.sh recorded in $GEARFAULT_SLURM_DIR/pids/ (default <repo>/.slurm/pids/),
# cancels the jobs still queued or running on that cluster, then stops slurmd, slurmctld, slurmdbd, MariaDB and
# munged in that order, each by its PID, and only if that PID still runs the program it recorded. It removes the
# /etc/slurm/slurm.conf link if it leads to this state folder's config. Packages, configs, logs and the job
# database stay, so the next start takes a second or so. Running it when nothing is up does nothing.
set -euo pipefail

PROG=stop_local_slurm
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
STATE=${GEARFAULT_SLURM_DIR:-$REPO/.slurm}
PIDS=$STATE/pids
CONF=$STATE/etc/slurm.conf
SYSTEM_CONF=/etc/slurm/slurm.conf
export SLURM_CONF=$CONF

die() {
  printf '%s: error: %s\n' "$PROG" "$*" >&2
  exit 1
}
[[ $(id -u) == 0 ]] || die "must run as root, like start_local_slurm.sh. Run: sudo $0"
if [[ ! -d $PIDS ]]; then
  echo "$PROG: nothing to stop: no $PIDS (start_local_slurm.sh has not run with GEARFAULT_SLURM_DIR=$STATE)"
  exit 0
fi
exec 9>"$STATE/.lock"
flock -w 120 9 || die "another start_local_slurm.sh or stop_local_slurm.sh has held $STATE/.lock for 2 minutes"

# ours NAME: print the recorded PID of NAME if it still runs NAME; forget a stale record.
ours() {
  local name=$1 file=$PIDS/$1.pid pid
  [[ -s $file ]] || return 1
  pid=$(tr -dc '0-9' <"$file")
  if [[ -n $pid && $(cat "/proc/$pid/comm" 2>/dev/null) == "$name" ]]; then
    echo "$pid"
  else
    echo "$PROG: $name: recorded pid ${pid:-?} no longer runs $name; forgetting it" >&2
    rm -f "$file"
    return 1
  fi
}

# Jobs first, so that no job step outlives its slurmd.
if ours slurmctld >/dev/null 2>&1; then
  jobs=$(timeout 10 squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ' || true)
  if [[ -n ${jobs// /} ]]; then
    echo "$PROG: cancelling jobs $jobs"
    # shellcheck disable=SC2086 # one argument per job id
    timeout 10 scancel $jobs || true
    for ((i = 0; i < 75; i++)); do
      [[ -z $(timeout 5 squeue -h -t R,CG,PD -o %A 2>/dev/null || true) ]] && break
      sleep 0.2
    done
  fi
fi

stop() {
  local name=$1 pid i
  if ! pid=$(ours "$name"); then
    return 0
  fi
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < 100; i++)); do
    [[ -d /proc/$pid ]] || break
    sleep 0.2
  done
  if [[ -d /proc/$pid ]]; then
    echo "$PROG: $name (pid $pid) still runs 20 s after SIGTERM: SIGKILL"
    kill -KILL "$pid" 2>/dev/null || true
    sleep 0.5
  fi
  rm -f "$PIDS/$name.pid"
  echo "$PROG: stopped $name (pid $pid)"
}
stop slurmd
stop slurmctld
stop slurmdbd
stop mariadbd
stop munged

if [[ -L $SYSTEM_CONF && $(readlink "$SYSTEM_CONF") == "$CONF" ]]; then
  rm -f "$SYSTEM_CONF"
  echo "$PROG: removed the link $SYSTEM_CONF -> $CONF"
fi
echo "$PROG: the local SLURM cluster of $STATE is stopped"
