#!/usr/bin/env bash
# start_local_slurm.sh: bring up a real single-node SLURM cluster on this machine, for testing gearfault's SLURM
# profile (tests/workflow/test_slurm.py, `make slurm-up`). See docs/cluster.md.
#
# For a Debian 12 (or Ubuntu) machine or container, run as root, with or without systemd, without cgroup delegation.
# It installs the missing Debian packages (munge slurmctld slurmd slurm-client; slurmdbd mariadb-server with
# accounting), runs the apt-get update only when the package lists lack slurmctld, then starts its own munged,
# slurmctld and slurmd (and MariaDB and slurmdbd with accounting). It ends with an `srun hostname` smoke test.
# It is idempotent: while the cluster is up, running it again only checks that the cluster answers.
#
# All state (configs, munge key and socket, spool, job state, logs, database, PID files) lives in one folder,
# $GEARFAULT_SLURM_DIR (default: <repo>/.slurm, which git ignores). Outside that folder the script writes only
# the Debian packages (with a temporary /usr/sbin/policy-rc.d during the install if the machine has none) and
# the symlink /etc/slurm/slurm.conf -> <state>/etc/slurm.conf, which must exist: the SLURM executor plugin's job
# step strips SLURM_CONF from the environment before its inner `srun`, which then reads the default path. The
# PIDs of the daemons this script starts are in <state>/pids/; stop_local_slurm.sh stops exactly those. One
# machine holds one such cluster (the SLURM ports and that link are per machine): while the cluster of another
# state folder runs, the script refuses to start and says how to stop it.
#
# Environment:
#   GEARFAULT_SLURM_DIR         state folder (default <repo>/.slurm); an absolute path without spaces
#   GEARFAULT_SLURM_ACCOUNTING  0 (default): no accounting database; Snakemake must check job states with
#                                  --slurm-status-command squeue (profiles/slurm-local does that)
#                               1: slurmdbd with a local MariaDB (on 127.0.0.1:$GEARFAULT_SLURM_DB_PORT), so that
#                                  sacct, the plugin's default status command and --slurm-efficiency-report work
#   GEARFAULT_SLURM_DB_PORT     MariaDB TCP port on 127.0.0.1 with accounting (default 3306)
#   GEARFAULT_SLURM_CPUS        CPUs the node advertises (default: the real count, from `slurmd -C`); more than
#                               the real count lets more single-CPU jobs run at once (config_overrides)
#   GEARFAULT_SLURM_SMOKE_TEST  1 (default): end with `srun hostname`; 0: skip it
#
# Exit status: 0 up; 2 this machine cannot host it (not root, no apt-get, packages not installable); 1 other errors.
#
# Network: every connection goes to 127.0.0.1 (SlurmctldHost=<host>(127.0.0.1), NodeAddr=127.0.0.1, MariaDB
# bound to 127.0.0.1), but slurmctld (6817), slurmd (6818) and slurmdbd (6819) listen on all addresses, as SLURM
# has no bind-address option: firewall those ports on a machine that is reachable from outside.
set -euo pipefail

T0=$(date +%s%N)
PROG=start_local_slurm
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
STATE=${GEARFAULT_SLURM_DIR:-$REPO/.slurm}
ACCOUNTING=${GEARFAULT_SLURM_ACCOUNTING:-0}
DB_PORT=${GEARFAULT_SLURM_DB_PORT:-3306}
CPUS=${GEARFAULT_SLURM_CPUS:-}
SMOKE=${GEARFAULT_SLURM_SMOKE_TEST:-1}
PARTITION=local
CLUSTER=gearfault
SYSTEM_CONF=/etc/slurm/slurm.conf

say() {
  local ms=$((($(date +%s%N) - T0) / 1000000))
  printf '[%s %3d.%01ds] %s\n' "$PROG" $((ms / 1000)) $((ms % 1000 / 100)) "$*"
}
die() {
  printf '%s: error: %s\n' "$PROG" "$*" >&2
  exit 1
}
# Exit status 2: this machine cannot host the cluster (not root, no apt-get, packages not installable);
# tests/workflow/test_slurm.py skips on it and fails on any other error.
cannot() {
  printf '%s: error: %s\n' "$PROG" "$*" >&2
  exit 2
}

# ---------------------------------------------------------------- checks
[[ $(id -u) == 0 ]] || cannot "must run as root: it installs Debian packages and runs the SLURM daemons as root." \
  "Run: sudo $0"
[[ $STATE == /* ]] || die "GEARFAULT_SLURM_DIR must be an absolute path, got '$STATE'"
[[ $STATE != *[[:space:]]* ]] || die "the state folder '$STATE' contains whitespace, which slurm.conf cannot" \
  "quote; set GEARFAULT_SLURM_DIR to a path without spaces"
[[ $ACCOUNTING == 0 || $ACCOUNTING == 1 ]] || die "GEARFAULT_SLURM_ACCOUNTING must be 0 or 1, got '$ACCOUNTING'"
[[ $SMOKE == 0 || $SMOKE == 1 ]] || die "GEARFAULT_SLURM_SMOKE_TEST must be 0 or 1, got '$SMOKE'"
[[ -z $CPUS || $CPUS =~ ^[1-9][0-9]*$ ]] || die "GEARFAULT_SLURM_CPUS must be a positive integer, got '$CPUS'"
[[ $DB_PORT =~ ^[1-9][0-9]*$ ]] || die "GEARFAULT_SLURM_DB_PORT must be a port number, got '$DB_PORT'"
MUNGE_SOCKET=$STATE/munge/munge.socket
# A unix socket path has at most 107 bytes.
((${#MUNGE_SOCKET} <= 100)) || die "the munge socket path '$MUNGE_SOCKET' is too long for a unix socket;" \
  "set GEARFAULT_SLURM_DIR to a shorter path"

ETC=$STATE/etc
RUN=$STATE/run   # the daemons' own PID files (each daemon removes its own when it exits)
PIDS=$STATE/pids # what this script started: read by stop_local_slurm.sh
LOG=$STATE/log
CONF=$ETC/slurm.conf
export SLURM_CONF=$CONF
mkdir -p "$ETC" "$RUN" "$PIDS" "$LOG" "$STATE/state" "$STATE/spool" "$STATE/munge"

# One run at a time (fd 9 is closed for every daemon, so that none holds the lock).
exec 9>"$STATE/.lock"
flock -w 120 9 || die "another start_local_slurm.sh or stop_local_slurm.sh has held $STATE/.lock for 2 minutes"

# ---------------------------------------------------------------- packages
PKGS=(munge slurmctld slurmd slurm-client)
((ACCOUNTING)) && PKGS+=(slurmdbd mariadb-server)
missing=()
if command -v dpkg-query >/dev/null; then
  for p in "${PKGS[@]}"; do
    [[ $(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true) == *' installed' ]] || missing+=("$p")
  done
else
  for b in munged slurmctld slurmd srun; do command -v "$b" >/dev/null || missing+=("$b"); done
  ((${#missing[@]} == 0)) || cannot "not a Debian system (no dpkg-query) and ${missing[*]} not found:" \
    "install SLURM and munge with your package manager, then run this script again"
fi
if ((${#missing[@]})); then
  command -v apt-get >/dev/null || cannot "packages ${missing[*]} are missing and apt-get is not available;" \
    "install them by hand, then run this script again"
  say "installing ${missing[*]} (apt-get, --no-install-recommends)"
  # (outputs are captured before matching: `cmd | grep -q` fails under pipefail when grep exits early)
  policy_out=$(apt-cache policy slurmctld 2>/dev/null || true)
  if [[ ! $policy_out =~ Candidate:\ [0-9] ]]; then
    say "package lists lack slurmctld: apt-get update"
    apt-get update -qq -o DPkg::Lock::Timeout=120 >"$LOG/apt-get-update.log" 2>&1 \
      || cannot "apt-get update failed (no network to the Debian mirror?); see $LOG/apt-get-update.log"
  fi
  # Package maintainer scripts must not start system daemons (munge's init script would start a second munged):
  # a policy-rc.d that denies every start, only for this install and only if the machine has none.
  policy=/usr/sbin/policy-rc.d
  own_policy=0
  if [[ ! -e $policy ]]; then
    printf '#!/bin/sh\n# temporary, from gearfault start_local_slurm.sh\nexit 101\n' >"$policy"
    chmod 755 "$policy"
    own_policy=1
  fi
  rc=0
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends -o DPkg::Lock::Timeout=120 \
    "${missing[@]}" >"$LOG/apt-get-install.log" 2>&1 || rc=$?
  ((own_policy)) && rm -f "$policy"
  ((rc == 0)) || cannot "apt-get install ${missing[*]} failed (exit $rc); see $LOG/apt-get-install.log"
fi
say "packages ok: slurm $(dpkg-query -W -f='${Version}' slurmctld 2>/dev/null || slurmctld -V)"

# ---------------------------------------------------------------- helpers
# alive NAME PIDFILE: the PID in PIDFILE runs a program called NAME.
alive() {
  local name=$1 file=$2 pid
  [[ -s $file ]] || return 1
  pid=$(tr -dc '0-9' <"$file")
  [[ -n $pid ]] && [[ $(cat "/proc/$pid/comm" 2>/dev/null) == "$name" ]]
}
# record NAME PIDFILE: remember that this script started NAME (its PID is in PIDFILE).
record() { tr -dc '0-9' <"$2" >"$PIDS/$1.pid"; }
# running NAME PIDFILE: NAME runs from this state folder (its PID file is here, so an earlier run of this script
# started it); record it if that run died before doing so, so that stop_local_slurm.sh stops it.
running() {
  alive "$1" "$2" || return 1
  alive "$1" "$PIDS/$1.pid" || record "$1" "$2"
  say "$1 already running (pid $(cat "$2"))"
}
# wait_until SECONDS WHAT CMD...: poll CMD every 0.2 s for SECONDS of wall time.
wait_until() {
  local secs=$1 what=$2 end
  shift 2
  end=$((SECONDS + secs))
  while ((SECONDS < end)); do
    "$@" >/dev/null 2>&1 && return 0
    sleep 0.2
  done
  die "timed out after ${secs} s waiting for $what"
}
# stop_ours NAME: stop NAME if this script started it (used to restart a daemon on a new config).
stop_ours() {
  local name=$1 pid i
  alive "$name" "$PIDS/$name.pid" || return 0
  pid=$(cat "$PIDS/$name.pid")
  kill "$pid"
  for ((i = 0; i < 100; i++)); do
    [[ -d /proc/$pid ]] || break
    sleep 0.2
  done
  [[ ! -d /proc/$pid ]] || die "$name (pid $pid) did not stop within 20 s; run stop_local_slurm.sh"
  rm -f "$PIDS/$name.pid"
  say "stopped $name (pid $pid): the configuration changed"
}
# port_user PORT: the program listening on TCP PORT, if any (empty when free, or without ss from iproute2).
port_user() {
  local out
  command -v ss >/dev/null || return 0
  out=$(ss -Hltnp "sport = :$1" 2>/dev/null || true)
  if [[ $out =~ users:\(\(\"([^\"]+)\",pid=([0-9]+) ]]; then
    echo "${BASH_REMATCH[1]} (pid ${BASH_REMATCH[2]})"
  fi
}
# need_port PORT DAEMON: die if PORT is taken (DAEMON would not start, or clients would reach another cluster).
need_port() {
  local user
  user=$(port_user "$1")
  [[ -z $user ]] || die "TCP port $1, which $2 needs, is in use by $user: another SLURM cluster runs on this" \
    "machine; stop it first (for another state folder of this script: GEARFAULT_SLURM_DIR=<that folder>" \
    "scripts/slurm/stop_local_slurm.sh)"
}
started=0

# ---------------------------------------------------------------- one cluster per machine
# The SLURM ports and /etc/slurm/slurm.conf belong to one cluster: while the cluster of another state folder
# (another checkout, or GEARFAULT_SLURM_DIR) runs, relinking the config would cut its jobs off.
if [[ -L $SYSTEM_CONF ]]; then
  target=$(readlink "$SYSTEM_CONF")
  other=${target%/etc/slurm.conf}
  if [[ $target != "$CONF" ]] && alive slurmctld "$other/run/slurmctld.pid"; then
    die "the local SLURM cluster of $other is running (slurmctld pid $(cat "$other/run/slurmctld.pid")), and one" \
      "machine holds one such cluster: use it (GEARFAULT_SLURM_DIR=$other), or stop it first with" \
      "GEARFAULT_SLURM_DIR=$other scripts/slurm/stop_local_slurm.sh"
  fi
fi

# ---------------------------------------------------------------- munge
# A munged of our own, with its key and socket in the state folder: a system munged (for example of a real
# cluster's client) is neither used nor disturbed.
KEY=$STATE/munge/munge.key
# munged wants its socket folder searchable by all (the key itself is readable by root only)
chmod 755 "$STATE/munge"
if [[ ! -s $KEY ]]; then
  if command -v mungekey >/dev/null; then
    mungekey --create --keyfile="$KEY"
  else
    dd if=/dev/urandom of="$KEY" bs=1024 count=1 status=none
  fi
  chmod 400 "$KEY"
fi
munge_ok() { munge -S "$MUNGE_SOCKET" -n </dev/null | unmunge -S "$MUNGE_SOCKET" >/dev/null; }
if alive munged "$RUN/munged.pid" && munge_ok 2>/dev/null; then
  running munged "$RUN/munged.pid"
else
  rm -f "$MUNGE_SOCKET" "$MUNGE_SOCKET.lock"
  /usr/sbin/munged --socket="$MUNGE_SOCKET" --key-file="$KEY" --pid-file="$RUN/munged.pid" \
    --log-file="$LOG/munged.log" --seed-file="$STATE/munge/munged.seed" 9>&- </dev/null >>"$LOG/munged.out" 2>&1 \
    || die "munged did not start; see $LOG/munged.log and $LOG/munged.out"
  wait_until 10 "munged to answer on $MUNGE_SOCKET" munge_ok
  record munged "$RUN/munged.pid"
  started=1
  say "munged started (pid $(cat "$PIDS/munged.pid"))"
fi

# ---------------------------------------------------------------- slurm.conf
NODE=$(hostname -s)
# first line: NodeName=vm CPUs=2 Boards=1 SocketsPerBoard=1 CoresPerSocket=2 ThreadsPerCore=1 RealMemory=...
HW=$(slurmd -C)
HW=${HW%%$'\n'*}
REAL_MEM=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$HW")
[[ -n $REAL_MEM ]] || die "could not read RealMemory from 'slurmd -C': $HW"
MEM=$((REAL_MEM * 85 / 100)) # headroom for the OS and the daemons
if [[ -n $CPUS ]]; then
  # Advertise CPUs that the hardware does not have (slurmd accepts it with config_overrides).
  NODE_LINE="NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM State=UNKNOWN"
  OVERRIDES="SlurmdParameters=config_overrides"
else
  NODE_LINE="$(sed -e "s/^NodeName=[^ ]*/NodeName=$NODE NodeAddr=127.0.0.1/" -e "s/RealMemory=[0-9]*/RealMemory=$MEM/" \
    <<<"$HW") State=UNKNOWN"
  OVERRIDES="# SlurmdParameters=config_overrides (only with GEARFAULT_SLURM_CPUS)"
fi
if ((ACCOUNTING)); then
  ACCOUNTING_CONF="JobAcctGatherType=jobacct_gather/linux
# sample every 2 s: the default 30 s misses the memory of jobs that take seconds
JobAcctGatherFrequency=task=2
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=127.0.0.1
AccountingStoragePort=6819
# the munge socket for connections to slurmdbd (AuthInfo covers the others)
AccountingStoragePass=$MUNGE_SOCKET"
else
  ACCOUNTING_CONF="JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none"
fi
NEW_CONF="# Written by gearfault scripts/slurm/start_local_slurm.sh; rewritten on every start (do not edit).
# A single-node cluster run by root without systemd and without cgroups (proctrack/linuxproc, task/none):
# CPUs and memory are booked, not enforced.
ClusterName=$CLUSTER
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$MUNGE_SOCKET
MpiDefault=none
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
# a job without --mem books 1 GB per CPU, not the whole node
DefMemPerCPU=1024
ReturnToService=2
SchedulerType=sched/backfill
# Finished jobs stay visible to squeue for 10 min: the plugin's squeue status checks need MinJobAge >= 3 x
# --slurm-init-seconds-before-status-checks, and they back off to one check every 180 s.
MinJobAge=600
StateSaveLocation=$STATE/state
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$RUN/slurmctld.pid
SlurmdPidFile=$RUN/slurmd.pid
SlurmctldLogFile=$LOG/slurmctld.log
SlurmdLogFile=$LOG/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
JobCompType=jobcomp/none
$ACCOUNTING_CONF
$OVERRIDES
$NODE_LINE
PartitionName=$PARTITION Nodes=ALL Default=YES MaxTime=INFINITE State=UP"
conf_changed=0
if [[ ! -f $CONF || "$(cat "$CONF")" != "$NEW_CONF" ]]; then
  printf '%s\n' "$NEW_CONF" >"$CONF"
  conf_changed=1
fi
# The default path must lead to this config (see the header).
mkdir -p "$(dirname "$SYSTEM_CONF")"
if [[ -L $SYSTEM_CONF ]]; then
  target=$(readlink "$SYSTEM_CONF")
  if [[ $target != "$CONF" ]]; then
    # relink only from a vanished config or a stopped cluster of another state folder (checked above)
    if [[ -e $target && $(head -n1 "$target") != '# Written by gearfault'* ]]; then
      die "$SYSTEM_CONF links to $target, which is not a config of this script: this machine seems to belong" \
        "to another SLURM cluster; remove the link by hand if it does not"
    fi
    ln -sfn "$CONF" "$SYSTEM_CONF"
    say "$SYSTEM_CONF relinked from $target"
  fi
elif [[ -e $SYSTEM_CONF ]]; then
  die "$SYSTEM_CONF exists and is not a link to $CONF: this machine has its own SLURM configuration, which" \
    "this script will not replace; move it away to use the local test cluster"
else
  ln -s "$CONF" "$SYSTEM_CONF"
fi
say "slurm.conf $( ((conf_changed)) && echo written || echo unchanged): $NODE_LINE"

# ---------------------------------------------------------------- MariaDB + slurmdbd (accounting only)
if ((ACCOUNTING)); then
  DB=$STATE/mysql
  DB_SOCKET=$DB/mysqld.sock
  mkdir -p "$DB/data"
  chown -R mysql:mysql "$DB"
  if [[ ! -d $DB/data/mysql ]]; then
    mariadb-install-db --no-defaults --user=mysql --datadir="$DB/data" --auth-root-authentication-method=socket \
      --skip-test-db >"$LOG/mariadb-install-db.log" 2>&1 \
      || die "mariadb-install-db failed; see $LOG/mariadb-install-db.log"
  fi
  db_ok() { mariadb --no-defaults --socket="$DB_SOCKET" -e 'select 1'; }
  if alive mariadbd "$DB/mariadbd.pid" && db_ok >/dev/null 2>&1; then
    running mariadbd "$DB/mariadbd.pid"
  else
    [[ -z $(port_user "$DB_PORT") ]] || die "TCP port $DB_PORT, which MariaDB would listen on, is in use by" \
      "$(port_user "$DB_PORT"); set GEARFAULT_SLURM_DB_PORT to a free port"
    rm -f "$DB_SOCKET"
    # innodb sizes as slurmdbd recommends (it warns below half of 1 GiB / 900 s)
    setsid /usr/sbin/mariadbd --no-defaults --user=mysql --datadir="$DB/data" --socket="$DB_SOCKET" \
      --pid-file="$DB/mariadbd.pid" --bind-address=127.0.0.1 --port="$DB_PORT" --log-error="$LOG/mariadbd.log" \
      --innodb-buffer-pool-size=512M --innodb-lock-wait-timeout=900 9>&- </dev/null >>"$LOG/mariadbd.out" 2>&1 &
    wait_until 60 "MariaDB on $DB_SOCKET (see $LOG/mariadbd.log)" db_ok
    wait_until 10 "the MariaDB PID file" test -s "$DB/mariadbd.pid"
    record mariadbd "$DB/mariadbd.pid"
    started=1
    say "MariaDB started (pid $(cat "$PIDS/mariadbd.pid"), 127.0.0.1:$DB_PORT)"
  fi
  # a local dummy password: the database listens on 127.0.0.1 only and holds nothing but job records
  mariadb --no-defaults --socket="$DB_SOCKET" -e "
    CREATE DATABASE IF NOT EXISTS slurm_acct_db;
    CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY 'slurm';
    GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';
    FLUSH PRIVILEGES;"
  NEW_DBD_CONF="# Written by gearfault scripts/slurm/start_local_slurm.sh
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
DbdHost=localhost
DbdAddr=127.0.0.1
DbdPort=6819
SlurmUser=root
LogFile=$LOG/slurmdbd.log
PidFile=$RUN/slurmdbd.pid
DebugLevel=info
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$DB_PORT
StorageUser=slurm
StoragePass=slurm
StorageLoc=slurm_acct_db"
  if [[ ! -f $ETC/slurmdbd.conf || "$(cat "$ETC/slurmdbd.conf")" != "$NEW_DBD_CONF" ]]; then
    (
      umask 077
      printf '%s\n' "$NEW_DBD_CONF" >"$ETC/slurmdbd.conf"
    )
    stop_ours slurmdbd
  fi
  chmod 600 "$ETC/slurmdbd.conf"
  if ! running slurmdbd "$RUN/slurmdbd.pid"; then
    need_port 6819 slurmdbd
    # slurmdbd reads slurmdbd.conf from the folder of SLURM_CONF
    /usr/sbin/slurmdbd 9>&- </dev/null >>"$LOG/slurmdbd.out" 2>&1 \
      || die "slurmdbd did not start; see $LOG/slurmdbd.log"
    wait_until 30 "slurmdbd (see $LOG/slurmdbd.log)" sacctmgr -n list cluster
    record slurmdbd "$RUN/slurmdbd.pid"
    started=1
    say "slurmdbd started (pid $(cat "$PIDS/slurmdbd.pid"))"
  fi
  listed() { grep -qx "$2" <<<"$(sacctmgr -n -P list "$1" format="$1")"; }
  listed cluster "$CLUSTER" || sacctmgr -i add cluster "$CLUSTER" >/dev/null
  listed account gearfault || sacctmgr -i add account gearfault Description=gearfault Organization=gearfault >/dev/null
  # root may submit with -A gearfault (slurm_account: gearfault), to try the plugin's account handling
  grep -qx 'gearfault|root' <<<"$(sacctmgr -n -P list assoc format=account,user)" \
    || sacctmgr -i add user root Account=gearfault >/dev/null
fi

if ((!ACCOUNTING)); then
  # switched from accounting to none: the database daemons this script started are not needed any more
  stop_ours slurmdbd
  stop_ours mariadbd
fi

# ---------------------------------------------------------------- slurmctld + slurmd
if ((conf_changed)); then
  stop_ours slurmd
  stop_ours slurmctld
fi
if ! running slurmctld "$RUN/slurmctld.pid"; then
  need_port 6817 slurmctld
  /usr/sbin/slurmctld 9>&- </dev/null >>"$LOG/slurmctld.out" 2>&1 \
    || die "slurmctld did not start; see $LOG/slurmctld.log"
  wait_until 30 "slurmctld to answer (see $LOG/slurmctld.log)" scontrol ping
  wait_until 10 "the slurmctld PID file" test -s "$RUN/slurmctld.pid"
  record slurmctld "$RUN/slurmctld.pid"
  started=1
  say "slurmctld started (pid $(cat "$PIDS/slurmctld.pid"))"
fi
if ! running slurmd "$RUN/slurmd.pid"; then
  need_port 6818 slurmd
  /usr/sbin/slurmd 9>&- </dev/null >>"$LOG/slurmd.out" 2>&1 || die "slurmd did not start; see $LOG/slurmd.log"
  wait_until 10 "the slurmd PID file (see $LOG/slurmd.log)" test -s "$RUN/slurmd.pid"
  record slurmd "$RUN/slurmd.pid"
  started=1
  say "slurmd started (pid $(cat "$PIDS/slurmd.pid"))"
fi
node_up() { [[ $(sinfo -h -n "$NODE" -o %t) =~ ^(idle|mix|alloc|comp) ]]; }
if ! node_up 2>/dev/null; then
  for ((i = 0; i < 50; i++)); do
    node_up 2>/dev/null && break
    sleep 0.2
  done
fi
if ! node_up 2>/dev/null; then
  # a node that was down when slurmctld last saw it stays down until resumed
  scontrol update nodename="$NODE" state=resume >/dev/null 2>&1 || true
  wait_until 15 "node $NODE to become idle (see $LOG/slurmd.log and $LOG/slurmctld.log)" node_up
fi
say "node up: $(sinfo -h -o 'partition %P, %D node %N, %t, %c CPUs, %m MB')"

if ((started == 0)); then
  say "the cluster was already up; nothing started"
elif ((SMOKE)); then
  out=$(timeout 60 srun -N1 -n1 -t 1 --mem=100 hostname 2>&1) \
    || die "smoke test 'srun hostname' failed: $out (see $LOG/slurmctld.log, $LOG/slurmd.log)"
  say "smoke test: srun hostname -> $out"
fi
status=squeue
((ACCOUNTING)) && status=sacct
say "cluster up (accounting=$ACCOUNTING; status command for Snakemake: $status). State: $STATE."
say "Run the workflow on it: make reproduce-slurm, or see docs/cluster.md. Stop it: scripts/slurm/stop_local_slurm.sh"
