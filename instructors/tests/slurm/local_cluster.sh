#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for testing grade_on_slurm.sh:
#
#   local_cluster.sh start DIR    # then: export SLURM_CONF=DIR/slurm.conf
#   local_cluster.sh stop DIR
#
# Installs nothing (Debian: slurm-wlm munge). `start` makes everything the daemons need in
# DIR: a MUNGE key and its own munged (socket, pid, log and seed files in DIR/munge), a
# slurm.conf with one node (this machine's CPUs, a little less memory than slurmd -C finds)
# and one partition, state, spool, logs and pid files; it starts munged, slurmctld and
# slurmd on ports that were free, and waits until sinfo shows the node idle. Nothing of the
# system's MUNGE or Slurm (/etc/munge, /etc/slurm, /run/munge, their services) is used, so
# daemons that the packages may have started do not matter. `stop` cancels the cluster's
# jobs and ends exactly the daemons that `start` started, by their pid files.
set -euo pipefail

usage() {
  echo "usage: $0 start|stop DIR" >&2
  exit 2
}
[ $# -eq 2 ] || usage
action=$1
if [ "$action" = stop ] && [ ! -d "$2" ]; then
  echo "local_cluster: no folder $2: nothing to stop" >&2
  exit 0
fi
mkdir -p "$2"
dir=$(cd "$2" && pwd)
conf=$dir/slurm.conf
export SLURM_CONF=$conf

# Bounds for a machine whose cores are busy with other work: the daemons start in seconds
# on an idle one.
start_seconds=${LOCAL_CLUSTER_START_SECONDS:-180}
stop_seconds=30

die() {
  echo "local_cluster: $*" >&2
  exit 1
}

# Whether process PID is still the daemon NAME (so that a recycled pid is never signalled)
# and has not ended.
alive() {
  local pid=$1 name=$2 state
  [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$name" ] || return 1
  # A zombie has ended: where pid 1 does not reap orphans (some containers), it stays.
  state=$(sed 's/^.*) //' "/proc/$pid/stat" 2>/dev/null | cut -d' ' -f1)
  [ -n "$state" ] && [ "$state" != Z ]
}

# The pid in a daemon's pid file when that process is still the daemon; else nothing.
running_pid() {
  local pid
  pid=$({ tr -cd '0-9' <"$1"; } 2>/dev/null || true)
  [ -z "$pid" ] || ! alive "$pid" "$2" || echo "$pid"
}

# Ends one daemon: SIGTERM, then SIGKILL if it has not ended within stop_seconds.
stop_daemon() {
  local pid_file=$1 name=$2 pid waited=0
  pid=$(running_pid "$pid_file" "$name")
  if [ -z "$pid" ]; then
    echo "local_cluster: $name of $dir was not running"
  else
    kill -TERM "$pid" 2>/dev/null || true
    while alive "$pid" "$name" && [ $waited -lt $((stop_seconds * 10)) ]; do
      sleep 0.1
      waited=$((waited + 1))
    done
    if alive "$pid" "$name"; then
      echo "local_cluster: $name (pid $pid) did not end within ${stop_seconds} s of SIGTERM: SIGKILL" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  fi
  rm -f "$pid_file"
}

stop_cluster() {
  if [ ! -f "$dir/slurm.conf" ]; then
    echo "local_cluster: $dir holds no cluster (no slurm.conf): nothing to stop" >&2
    return 0
  fi
  # Running jobs first, while the controller can still end them (their slurmstepd and the
  # programs they run are not among the daemons of the pid files).
  if [ -n "$(running_pid "$dir/slurmctld.pid" slurmctld)" ]; then
    scancel --quiet --full "--user=$(id -un)" 2>/dev/null || true
    local waited=0
    while [ -n "$(squeue --noheader --user="$(id -un)" 2>/dev/null)" ] && [ $waited -lt $stop_seconds ]; do
      sleep 1
      waited=$((waited + 1))
    done
  fi
  stop_daemon "$dir/slurmd.pid" slurmd
  stop_daemon "$dir/slurmctld.pid" slurmctld
  stop_daemon "$dir/munge/munged.pid" munged
}

# The last lines of each daemon's log, for a message on failure.
show_logs() {
  local log
  for log in "$dir/munge/munged.log" "$dir/log/slurmctld.log" "$dir/log/slurmd.log"; do
    [ -f "$log" ] || continue
    echo "--- last lines of $log" >&2
    tail -n 15 "$log" >&2
  done
}

# A TCP port on which nothing listens now, from a pseudo-random start in 20000..29999 (two
# clusters at once, such as two checkouts' tests, are unlikely to pick the same one).
free_port() {
  local port=$((20000 + (RANDOM * 7 + $1) % 10000)) tries=0
  while (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; do
    port=$((20000 + (port - 20000 + 1) % 10000))
    tries=$((tries + 1))
    [ $tries -lt 100 ] || die "no free TCP port found in 20000..29999"
  done
  echo "$port"
}

start_cluster() {
  local program
  for program in munged slurmctld slurmd sinfo; do
    command -v "$program" >/dev/null || die "$program not found (Debian: apt-get install slurm-wlm munge)"
  done
  [ -z "$(running_pid "$dir/slurmctld.pid" slurmctld)" ] || die "$dir: a cluster runs there already (stop it first)"

  # munged wants every folder above its socket searchable by all, and the key private.
  chmod 755 "$dir"
  local above=$dir
  while [ "$above" != / ]; do
    above=$(dirname "$above")
    case $(stat -c %A "$above") in
    *[xt]) ;;
    *) die "$above: munged needs every folder above its socket searchable by all (chmod o+x $above, or another DIR)" ;;
    esac
  done
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
  chmod 755 "$dir/munge"
  if [ ! -s "$dir/munge/munge.key" ]; then
    (umask 077 && dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none)
  fi
  munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" ||
    {
      show_logs
      die "munged did not start"
    }

  # The node as slurmd sees the hardware, with RealMemory 10 % below what it finds, so that
  # the node is not drained when the memory it counts varies a little.
  local node hardware memory
  node=$(hostname -s)
  hardware=$(slurmd -C | head -n 1)
  memory=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$hardware")
  [ -n "$memory" ] || die "slurmd -C did not report RealMemory: $hardware"
  hardware=$(sed -e 's/^NodeName=[^ ]* //' -e "s/RealMemory=[0-9]*/RealMemory=$((memory * 9 / 10))/" <<<"$hardware")

  local controller_port node_port
  controller_port=$(free_port 0)
  node_port=$(free_port 1)
  while [ "$node_port" = "$controller_port" ]; do node_port=$(free_port 1); done

  # An empty plugin stack: nothing of /etc/slurm/plugstack.conf.d.
  : >"$dir/plugstack.conf"
  cat >"$conf" <<EOF
# A single-node cluster for tests (instructors/tests/slurm/local_cluster.sh).
ClusterName=cglibtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$controller_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
PlugStackConfig=$dir/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
ReturnToService=2
SlurmctldTimeout=300
SlurmdTimeout=300
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node $hardware State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

  slurmctld -f "$conf" -i || {
    show_logs
    stop_cluster
    die "slurmctld did not start"
  }
  slurmd -f "$conf" || {
    show_logs
    stop_cluster
    die "slurmd did not start"
  }

  local waited=0 state=""
  while [ $waited -lt "$start_seconds" ]; do
    state=$(sinfo --noheader --nodes="$node" --format=%T 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 1
    waited=$((waited + 1))
  done
  if [ "$state" != idle ]; then
    show_logs
    stop_cluster
    die "node $node not idle after ${start_seconds} s (state: ${state:-none}); daemons stopped"
  fi
  echo "local_cluster: node $node idle after about ${waited} s; export SLURM_CONF=$conf"
}

case $action in
start) start_cluster ;;
stop) stop_cluster ;;
*) usage ;;
esac
