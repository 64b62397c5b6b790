#!/usr/bin/env bash
# Submit: run the job script as a detached process; print its job id (as sbatch would).
set -euo pipefail
jobscript="${@: -1}"
spool="${SERVOREPRO_SPOOL:-.snakemake/local-cluster}"
mkdir -p "$spool"
id="job$(date +%s%N)$$"
nohup bash -c "bash '$jobscript' > '$spool/$id.out' 2>&1; echo \$? > '$spool/$id.exit'" \
  > /dev/null 2>&1 &
echo "$!" > "$spool/$id.pid"
echo "$id"
