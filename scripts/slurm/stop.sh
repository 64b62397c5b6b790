#!/usr/bin/env bash
# Stop the one-node SLURM started by scripts/slurm/start.sh: cancel its jobs, then stop
# exactly the daemons it recorded in $SERVOREPRO_SLURM_DIR/pids (each PID checked against
# its program name, so a reused PID is never signalled), slurmd and slurmctld before munged.
# Removes the /etc/slurm/slurm.conf symlink start.sh made (only if it still points to its
# slurm.conf). Idempotent: nothing recorded, nothing to do. The logs stay in
# $SERVOREPRO_SLURM_DIR/log.
#
#   bash scripts/slurm/stop.sh            stop
#   bash scripts/slurm/stop.sh --check    exit 0 when every recorded daemon is alive
set -uo pipefail

dir="${SERVOREPRO_SLURM_DIR:-/tmp/servorepro-slurm}"
pids="$dir/pids"
say() { echo "slurm/stop: $*" >&2; }

# alive NAME PID: the process PID is running the program NAME.
alive() {
  local argv0
  [ -n "$2" ] && [ -r "/proc/$2/cmdline" ] || return 1
  argv0="$(tr '\0' '\n' < "/proc/$2/cmdline" 2>/dev/null | head -n 1)"
  [ "$(basename -- "$argv0")" = "$1" ]
}

if [ "${1:-}" = --check ]; then
  [ -s "$pids" ] || exit 1
  while read -r name pid; do alive "$name" "$pid" || exit 1; done < "$pids"
  exit 0
fi

if [ ! -f "$pids" ]; then
  say "nothing to stop (no $pids)"
  exit 0
fi

declare -A pid_of=()
while read -r name pid; do [ -n "${name:-}" ] && pid_of[$name]="$pid"; done < "$pids"

# Cancel the jobs first, so that no job step outlives its slurmd.
if alive slurmctld "${pid_of[slurmctld]:-}"; then
  export SLURM_CONF="$dir/slurm.conf"
  jobs="$(timeout 10 squeue -h -t PD,R,CG,S -o %i 2>/dev/null | tr '\n' ' ')"
  if [ -n "${jobs// /}" ]; then
    say "cancelling jobs $jobs"
    # shellcheck disable=SC2086
    timeout 10 scancel $jobs 2>/dev/null || true
    for _ in $(seq 40); do
      [ -z "$(timeout 5 squeue -h -t PD,R,CG,S -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
fi

for name in slurmd slurmctld munged; do
  pid="${pid_of[$name]:-}"
  alive "$name" "$pid" || continue
  kill -TERM "$pid" 2>/dev/null
  for _ in $(seq 40); do alive "$name" "$pid" || break; sleep 0.25; done
  if alive "$name" "$pid"; then
    say "$name ($pid) ignored SIGTERM for 10 s: SIGKILL"
    kill -KILL "$pid" 2>/dev/null
  fi
  say "stopped $name ($pid)"
done
if [ -f "$dir/linked" ]; then
  link="$(cat "$dir/linked")"
  if [ -L "$link" ] && [ "$(readlink "$link")" = "$dir/slurm.conf" ]; then
    rm -f "$link" && say "removed the symlink $link"
  fi
  rm -f "$dir/linked"
fi
rm -f "$pids" "$dir/env"
exit 0
