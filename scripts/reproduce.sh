#!/usr/bin/env bash
# Set up, then run the full reproduction on all cores; writes results/ledger.md.
# Extra arguments go to snakemake (e.g. a single target: bash scripts/reproduce.sh rootshift_fig1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
cd "$root"
snakemake --workflow-profile workflow/profiles/default "$@"
echo "Ledger: $root/results/ledger.md"
