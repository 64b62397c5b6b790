#!/usr/bin/env bash
# Start a one-node SLURM on this machine (CI, or trying the SLURM profile on a workstation):
# a private munged, slurmctld and slurmd, all in the foreground (-F/-D) in the background of
# this script, their PIDs recorded so that scripts/slurm/stop.sh stops exactly these.
#
#   sudo bash scripts/slurm/start.sh        # then: source /tmp/servorepro-slurm/env
#
# Root, non-interactive. Installs the Debian packages slurmctld slurmd slurm-client munge
# when they are missing (set SERVOREPRO_SLURM_INSTALL=0 to forbid that). No accounting
# (AccountingStorageType=accounting_storage/none, as on many small clusters), MinJobAge=600
# so squeue keeps finished jobs, no cgroups (proctrack/linuxproc, task/none). Everything
# lives in $SERVOREPRO_SLURM_DIR (default /tmp/servorepro-slurm): slurm.conf, the munge key
# and socket, spool, logs. Outside it, only the symlink /etc/slurm/slurm.conf -> that
# slurm.conf (job steps look there), made when the machine has no slurm.conf of its own
# and removed by stop.sh; $SERVOREPRO_SLURM_DIR/env exports SLURM_CONF as well.
#
# Idempotent: when the daemons recorded there are alive and the node answers, it says so and
# exits 0. Exits non-zero with the reason (and the daemon logs) when SLURM cannot be started.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export SERVOREPRO_SLURM_DIR="${SERVOREPRO_SLURM_DIR:-/tmp/servorepro-slurm}"
dir="$SERVOREPRO_SLURM_DIR"
port="${SERVOREPRO_SLURM_PORT:-6817}"   # slurmctld; slurmd uses port + 1
conf="$dir/slurm.conf"
pids="$dir/pids"
t0=$(date +%s.%N)

say() { echo "slurm/start: $*" >&2; }
started=0
fail() {
  say "cannot start SLURM: $*"
  if [ "$started" = 1 ]; then
    for log in "$dir"/log/*.log "$dir"/log/*.out; do
      [ -s "$log" ] && { echo "--- $log (last lines)" >&2; tail -n 15 "$log" >&2; }
    done
    bash "$here/stop.sh" >&2 || true
  fi
  exit 1
}

# Already running (started by this script, every daemon alive, the node answering)?
if [ -f "$pids" ] && bash "$here/stop.sh" --check 2>/dev/null &&
   SLURM_CONF="$conf" timeout 10 sinfo -h >/dev/null 2>&1; then
  say "already running ($dir; source $dir/env)"
  exit 0
fi
if [ -f "$pids" ]; then
  say "a previous start in $dir is incomplete: stopping what is left of it"
  bash "$here/stop.sh" >&2
fi

[ "$(id -u)" = 0 ] || fail "needs root (slurmd runs jobs as root here); run it with sudo"

missing=()
for cmd in munged mungekey slurmctld slurmd slurmstepd sbatch squeue scontrol sinfo srun; do
  command -v "$cmd" >/dev/null 2>&1 || missing+=("$cmd")
done
if [ ${#missing[@]} -gt 0 ]; then
  [ "${SERVOREPRO_SLURM_INSTALL:-1}" != 0 ] ||
    fail "missing ${missing[*]} (SERVOREPRO_SLURM_INSTALL=0: not installing)"
  command -v apt-get >/dev/null 2>&1 ||
    fail "missing ${missing[*]}; install SLURM and munge (Debian: slurmctld slurmd slurm-client munge)"
  say "installing slurmctld slurmd slurm-client munge (missing: ${missing[*]})"
  apt_install() {
    DEBIAN_FRONTEND=noninteractive timeout 600 apt-get install -y -q --no-install-recommends \
      slurmctld slurmd slurm-client munge > "${TMPDIR:-/tmp}/servorepro-slurm-apt.log" 2>&1
  }
  if ! apt_install; then
    DEBIAN_FRONTEND=noninteractive timeout 300 apt-get update -q > /dev/null 2>&1 || true
    apt_install || fail "apt-get install slurmctld slurmd slurm-client munge failed:
$(tail -n 5 "${TMPDIR:-/tmp}/servorepro-slurm-apt.log")"
  fi
  for cmd in "${missing[@]}"; do
    command -v "$cmd" >/dev/null 2>&1 || fail "$cmd still missing after apt-get install"
  done
fi

for p in "$port" "$((port + 1))"; do
  if (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
    fail "port $p is in use (another SLURM?); set SERVOREPRO_SLURM_PORT to a free port"
  fi
done

# Job steps started inside a job find the configuration at the default path only (the
# jobstep plugin drops SLURM_* variables, SLURM_CONF included, before its nested srun):
# link /etc/slurm/slurm.conf to this one, unless the machine has a slurm.conf of its own.
etc_conf=/etc/slurm/slurm.conf
if [ -L "$etc_conf" ] && [ "$(readlink "$etc_conf")" = "$conf" ]; then
  rm -f "$etc_conf"   # left behind by an earlier start that was not stopped
fi
if [ -e "$etc_conf" ] || [ -L "$etc_conf" ]; then
  fail "$etc_conf exists (a SLURM is configured on this machine): use that cluster, or move" \
    "the file away to start the one-node SLURM"
fi
# A fresh state every start: no jobs or node state carried over.
if [ -n "$(ls -A "$dir" 2>/dev/null)" ] &&
   ! grep -qs '^# One-node SLURM written by scripts/slurm/start.sh' "$dir/slurm.conf"; then
  fail "$dir is not empty and holds no slurm.conf of this script: set SERVOREPRO_SLURM_DIR" \
    "to a new folder"
fi
rm -rf "$dir"
mkdir -p "$dir"/{munge,spool/ctld,spool/d,log}
chmod 755 "$dir" "$dir/munge"   # the munge socket is reachable, the key file is 0600
: > "$pids"
started=1

# munged: private key and socket, so a system munge (if any) is neither used nor disturbed.
mungekey --create --keyfile="$dir/munge/munge.key" 2>"$dir/log/mungekey.log" ||
  fail "mungekey could not create a key"
sock="$dir/munge/munge.socket"
nohup munged --foreground --force --socket="$sock" --key-file="$dir/munge/munge.key" \
  --log-file="$dir/log/munged.log" --pid-file="$dir/munge/munged.pid" \
  --seed-file="$dir/munge/munged.seed" </dev/null >"$dir/log/munged.out" 2>&1 &
echo "munged $!" >> "$pids"
for _ in $(seq 50); do [ -S "$sock" ] && break; sleep 0.2; done
munge -n -S "$sock" 2>/dev/null | unmunge -S "$sock" >/dev/null 2>&1 || fail "munged did not start"

host="$(hostname -s)"
node="$(slurmd -C | head -n 1)"   # this machine's CPUs, sockets, cores, threads, memory
mem="$(grep -o 'RealMemory=[0-9]*' <<<"$node" | cut -d= -f2)"
node="${node/RealMemory=$mem/RealMemory=$((mem * 9 / 10))}"
cat > "$conf" <<EOF
# One-node SLURM written by scripts/slurm/start.sh (stopped by scripts/slurm/stop.sh).
ClusterName=servorepro
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/spool/ctld
SlurmdSpoolDir=$dir/spool/d
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
# Finished jobs stay visible to squeue for 10 minutes (the status command without sacct).
MinJobAge=600
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
mkdir -p /etc/slurm
ln -s "$conf" "$etc_conf"
echo "$etc_conf" > "$dir/linked"
echo "export SLURM_CONF=$conf" > "$dir/env"
export SLURM_CONF="$conf"

nohup slurmctld -D -c -f "$conf" </dev/null >"$dir/log/slurmctld.out" 2>&1 &
echo "slurmctld $!" >> "$pids"
nohup slurmd -D -N "$host" -f "$conf" </dev/null >"$dir/log/slurmd.out" 2>&1 &
echo "slurmd $!" >> "$pids"

state=""
for _ in $(seq 60); do
  state="$(timeout 5 sinfo -h -N -n "$host" -o %T 2>/dev/null || true)"
  [ "$state" = idle ] && break
  bash "$here/stop.sh" --check 2>/dev/null || fail "a daemon exited during start-up"
  sleep 0.5
done
[ "$state" = idle ] || fail "node $host not idle after 30 s (state: ${state:-no answer})"
out="$(timeout 60 srun -N1 -n1 -t 1 hostname 2>&1)" || fail "srun hostname failed: $out"

secs="$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')"
say "one-node SLURM up in $secs s (node $host, partition debug, no accounting," \
  "MinJobAge=600); source $dir/env"
