#!/usr/bin/env bash
# Status of a submitted job: running, success or failed (the cluster-generic protocol).
spool="${SERVOREPRO_SPOOL:-.snakemake/local-cluster}"
id="$1"
if [ -f "$spool/$id.exit" ]; then
  if [ "$(cat "$spool/$id.exit")" = "0" ]; then echo success; else echo failed; fi
elif [ -f "$spool/$id.pid" ] && kill -0 "$(cat "$spool/$id.pid")" 2>/dev/null; then
  echo running
elif [ -f "$spool/$id.pid" ]; then
  # The process is gone without writing its exit code: it was killed.
  sleep 1; [ -f "$spool/$id.exit" ] && exec "$0" "$id"; echo failed
else
  echo failed
fi
