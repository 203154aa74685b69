#!/usr/bin/env bash
# A single-node Slurm on this machine, for tests/sweep/test_slurm.sh and for
# trying `tools/sweep slurm` without a cluster.
#
# Usage: scripts/setup_slurm.sh [start|stop|status]
#   start (default)  install slurm-wlm and munge where missing (apt-get, needs
#                    root), create a munge key, write a minimal
#                    /etc/slurm/slurm.conf (one node: this host, its CPU count
#                    and memory; partition "debug"), start munged, slurmctld
#                    and slurmd, and wait (bounded) until the node is idle.
#                    Idempotent: what is installed, written or running is
#                    kept. An /etc/slurm/slurm.conf not written by this script
#                    is used as it is.
#   stop             stop the daemons this script started (by the pids it
#                    recorded); daemons it did not start are left alone.
#   status           print what runs and whether the node is usable.
# Exit status 0 done, 1 failed (one line on stderr says why), 2 usage.
set -u

action="${1:-start}"
state_dir=/run/grainshock-slurm
started_file="$state_dir/started"
conf_dir=/etc/slurm
conf="$conf_dir/slurm.conf"
marker="# written by grainshock scripts/setup_slurm.sh"
partition=debug

log() { echo "setup_slurm: $*"; }
die() { echo "setup_slurm: error: $*" >&2; exit 1; }

# pid_alive PID NAME: PID runs a process whose command name is NAME
pid_alive() {
  [ -n "$1" ] && [ -r "/proc/$1/comm" ] && [ "$(cat "/proc/$1/comm" 2>/dev/null)" = "$2" ]
}
pid_from_file() { [ -r "$1" ] && tr -dc '0-9' <"$1"; }

munge_pidfile=/run/munge/munged.pid
slurmctld_pidfile=/run/slurmctld.pid
slurmd_pidfile=/run/slurmd.pid

daemon_pid() {  # daemon_pid NAME: pid of the running daemon NAME, or empty
  local f
  case "$1" in
    munged) f="$munge_pidfile" ;;
    slurmctld) f="$slurmctld_pidfile" ;;
    slurmd) f="$slurmd_pidfile" ;;
  esac
  local p
  p="$(pid_from_file "$f")"
  if pid_alive "$p" "$1"; then echo "$p"; fi
}

record_started() {
  mkdir -p "$state_dir"
  echo "$1 $2" >>"$started_file"
}

stop_all() {
  if [ ! -s "$started_file" ]; then
    log "no daemons started by this script are recorded; nothing stopped"
    return 0
  fi
  local name pid n rc=0
  # reverse order of starting: slurmd, slurmctld, munged
  for name in slurmd slurmctld munged; do
    pid="$(awk -v n="$name" '$1 == n { p = $2 } END { print p }' "$started_file")"
    [ -n "$pid" ] || continue
    if pid_alive "$pid" "$name"; then
      kill -TERM "$pid" 2>/dev/null
      for n in $(seq 1 100); do pid_alive "$pid" "$name" || break; sleep 0.1; done
      if pid_alive "$pid" "$name"; then
        kill -KILL "$pid" 2>/dev/null
        sleep 0.5
      fi
      if pid_alive "$pid" "$name"; then
        echo "setup_slurm: error: $name (pid $pid) did not stop" >&2; rc=1
      else
        log "stopped $name (pid $pid)"
      fi
    else
      log "$name (pid $pid) was not running"
    fi
  done
  [ "$rc" -eq 0 ] && rm -f "$started_file"
  return "$rc"
}

node_name() { hostname -s 2>/dev/null || hostname; }

status_all() {
  local name
  for name in munged slurmctld slurmd; do
    if [ -n "$(daemon_pid "$name")" ]; then log "$name running (pid $(daemon_pid "$name"))"; else log "$name not running"; fi
  done
  if command -v sinfo >/dev/null 2>&1; then
    sinfo -h -o "%P %D %T %c %m" 2>&1 | sed 's/^/setup_slurm: sinfo: /'
  fi
}

case "$action" in
  stop) stop_all; exit $? ;;
  status) status_all; exit 0 ;;
  start) ;;
  -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
  *) echo "setup_slurm: error: unknown action '$action' (start, stop or status)" >&2; exit 2 ;;
esac

# ---- start -------------------------------------------------------------------
is_root=0
[ "$(id -u)" -eq 0 ] && is_root=1

# An already working Slurm (a cluster, or an earlier start): nothing to do.
if command -v sinfo >/dev/null 2>&1 && timeout 10 scontrol ping 2>/dev/null | grep -q ' is UP' \
   && [ -n "$(timeout 10 sinfo -h -o '%T' 2>/dev/null | grep -E '^(idle|mixed|allocated|completing)' | head -1)" ]; then
  log "Slurm is up: $(timeout 10 sinfo -h -o '%P %D nodes %T' 2>/dev/null | head -1)"
  exit 0
fi

[ "$is_root" -eq 1 ] || die "Slurm is not running and starting it needs root (run as root, or use a machine with Slurm)"

need_install=()
command -v munged >/dev/null 2>&1 || [ -x /usr/sbin/munged ] || need_install+=(munge)
for b in slurmctld slurmd sbatch; do
  if ! command -v "$b" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$b" ]; then need_install+=(slurm-wlm); break; fi
done
if [ "${#need_install[@]}" -gt 0 ]; then
  command -v apt-get >/dev/null 2>&1 || die "no apt-get to install ${need_install[*]}"
  log "installing ${need_install[*]} (apt-get)"
  export DEBIAN_FRONTEND=noninteractive
  apt_opts=(-y -q --no-install-recommends -o DPkg::Lock::Timeout=300)
  if ! apt-get install "${apt_opts[@]}" "${need_install[@]}" >/tmp/setup_slurm_apt.log 2>&1; then
    timeout 600 apt-get update -q -o DPkg::Lock::Timeout=300 >>/tmp/setup_slurm_apt.log 2>&1
    timeout 900 apt-get install "${apt_opts[@]}" "${need_install[@]}" >>/tmp/setup_slurm_apt.log 2>&1 ||
      die "apt-get install ${need_install[*]} failed: $(tail -1 /tmp/setup_slurm_apt.log) (log: /tmp/setup_slurm_apt.log)"
  fi
fi
export PATH="$PATH:/usr/sbin:/sbin"

# ---- munge -------------------------------------------------------------------
getent passwd munge >/dev/null 2>&1 || die "no 'munge' user (the munge package creates it)"
install -d -o munge -g munge -m 0700 /etc/munge /var/lib/munge /var/log/munge
install -d -o munge -g munge -m 0755 /run/munge
if [ ! -s /etc/munge/munge.key ]; then
  if command -v mungekey >/dev/null 2>&1; then
    mungekey --create --keyfile=/etc/munge/munge.key --force >/dev/null 2>&1 ||
      dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
  else
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
  fi
  log "created /etc/munge/munge.key"
fi
chown munge:munge /etc/munge/munge.key
chmod 0400 /etc/munge/munge.key
if [ -z "$(daemon_pid munged)" ]; then
  if munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    log "munged is running (not started by this script)"
  else
    runuser -u munge -- /usr/sbin/munged >/tmp/setup_slurm_munged.log 2>&1 ||
      die "munged did not start: $(tail -1 /tmp/setup_slurm_munged.log)"
    for _ in $(seq 1 50); do [ -n "$(daemon_pid munged)" ] && break; sleep 0.1; done
    [ -n "$(daemon_pid munged)" ] || die "munged did not write $munge_pidfile"
    record_started munged "$(daemon_pid munged)"
    log "started munged (pid $(daemon_pid munged))"
  fi
fi
munge -n 2>/dev/null | unmunge >/dev/null 2>&1 || die "munge does not work (munge -n | unmunge failed)"

# ---- slurm.conf ----------------------------------------------------------------
node="$(node_name)"
cpus="$(nproc 2>/dev/null || echo 1)"
mem_mb="$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 }' /proc/meminfo)"
if [ -r /sys/fs/cgroup/memory.max ] && [ "$(cat /sys/fs/cgroup/memory.max)" != max ]; then
  cg_mb=$(( $(cat /sys/fs/cgroup/memory.max) / 1048576 ))
  [ "$cg_mb" -lt "$mem_mb" ] && mem_mb="$cg_mb"
fi
mem_mb=$(( mem_mb * 95 / 100 ))  # what slurmd sees is a little less than MemTotal
[ "$mem_mb" -ge 1 ] || mem_mb=1
mkdir -p "$conf_dir"
if [ ! -e "$conf" ] || grep -qF "$marker" "$conf"; then
  new="$(mktemp)"
  cat >"$new" <<EOF
$marker
# A single-node cluster on $node for tests; rewrite freely (the script
# rewrites files that carry the line above).
ClusterName=grainshock
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdParameters=config_overrides
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=$slurmctld_pidfile
SlurmdPidFile=$slurmd_pidfile
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=60
InactiveLimit=0
MinJobAge=300
KillWait=10
Waittime=0
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=$partition Nodes=$node Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
  if [ -e "$conf" ] && cmp -s "$new" "$conf"; then
    rm -f "$new"
  else
    install -m 0644 "$new" "$conf"; rm -f "$new"
    log "wrote $conf (node $node, $cpus CPUs, $mem_mb MB)"
    # a running controller reads a changed file on reconfigure
    if [ -n "$(daemon_pid slurmctld)" ]; then scontrol reconfigure >/dev/null 2>&1 || true; fi
  fi
else
  log "using the existing $conf (not written by this script)"
fi
install -d -m 0755 /var/spool/slurmctld /var/spool/slurmd /var/log/slurm

# ---- daemons -----------------------------------------------------------------
start_daemon() {  # start_daemon NAME
  local name="$1"
  if [ -n "$(daemon_pid "$name")" ]; then
    log "$name is running (pid $(daemon_pid "$name"))"
    return 0
  fi
  "/usr/sbin/$name" >"/tmp/setup_slurm_$name.log" 2>&1 ||
    die "$name did not start: $(tail -1 "/tmp/setup_slurm_$name.log") (see /var/log/slurm/$name.log)"
  local _
  for _ in $(seq 1 100); do [ -n "$(daemon_pid "$name")" ] && break; sleep 0.1; done
  [ -n "$(daemon_pid "$name")" ] ||
    die "$name exited after starting: $(tail -1 "/var/log/slurm/$name.log" 2>/dev/null)"
  record_started "$name" "$(daemon_pid "$name")"
  log "started $name (pid $(daemon_pid "$name"))"
}

start_daemon slurmctld
ok=0
for _ in $(seq 1 60); do
  if timeout 5 scontrol ping 2>/dev/null | grep -q ' is UP'; then ok=1; break; fi
  sleep 0.5
done
[ "$ok" -eq 1 ] || die "slurmctld does not answer scontrol ping after 30 s (see /var/log/slurm/slurmctld.log)"
start_daemon slurmd

# Wait (60 s at most) for the node to be usable; resume it if it came up down
# or drained (e.g. left so by an earlier run).
state=""
for i in $(seq 1 120); do
  state="$(timeout 5 sinfo -h -n "$node" -o '%T' 2>/dev/null | head -1)"
  case "$state" in
    idle|mixed|allocated|completing) break ;;
    down*|drain*|drained*|fail*)
      [ $((i % 10)) -eq 1 ] && scontrol update nodename="$node" state=resume >/dev/null 2>&1 ;;
  esac
  sleep 0.5
done
case "$state" in
  idle|mixed|allocated|completing) ;;
  *) die "node $node is '$state' after 60 s: $(timeout 5 sinfo -h -R 2>/dev/null | head -1) (see /var/log/slurm/slurmd.log)" ;;
esac
log "Slurm is up: partition $partition, node $node ($cpus CPUs, $mem_mb MB), state $state"
exit 0
