#!/usr/bin/env bash
# Set up, then run the full reproduction on all cores; writes results/ledger.md and the
# HTML report results/report.html.
# Extra arguments go to snakemake (e.g. a single target: bash scripts/reproduce.sh rootshift_fig1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
cd "$root"
status=0
snakemake --workflow-profile workflow/profiles/default "$@" || status=$?
report=""
if [ -f results/ledger.md ] && [ "$#" -eq 0 ] && [ "$status" -eq 0 ]; then
  # The browsable report (front page, a ledger page per document, figures with their data
  # and checks); it needs the outputs of every implemented target, so it is built after a
  # complete run only.
  snakemake --report results/report.html --report-stylesheet workflow/report/style.css
  report="$root/results/report.html"
fi
if [ -f results/ledger.csv ]; then
  python - <<'PY'
import pandas as pd
ledger = pd.read_csv("results/ledger.csv")
counts = ledger["outcome"].value_counts()
print("Outcomes: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
PY
  echo "Ledger: $root/results/ledger.md"
fi
if [ -n "$report" ]; then
  echo "Report: $report"
fi
exit "$status"
