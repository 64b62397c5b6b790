#!/usr/bin/env bash
# Cancel submitted jobs (ids as arguments).
spool="${SERVOREPRO_SPOOL:-.snakemake/local-cluster}"
for id in "$@"; do
  [ -f "$spool/$id.pid" ] && kill "$(cat "$spool/$id.pid")" 2>/dev/null
done
exit 0
