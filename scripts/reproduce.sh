#!/usr/bin/env bash
# Set up, then run the full reproduction on all cores; writes results/ledger.md.
# Extra arguments go to snakemake (e.g. a single target: bash scripts/reproduce.sh rootshift_fig1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
cd "$root"
status=0
snakemake --workflow-profile workflow/profiles/default "$@" || status=$?
if [ -f results/ledger.md ]; then
  # The browsable report (figures with captions, the ledger as front page); it needs the
  # outputs of every implemented target, so it is built after a complete run only.
  if [ "$#" -eq 0 ] && [ "$status" -eq 0 ]; then
    snakemake --report results/report.html
    echo "Report: $root/results/report.html"
  fi
  python - <<'PY'
import pandas as pd
ledger = pd.read_csv("results/ledger.csv")
counts = ledger["outcome"].value_counts()
print("Outcomes: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
PY
  echo "Ledger: $root/results/ledger.md"
fi
exit "$status"
