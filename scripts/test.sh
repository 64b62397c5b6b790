#!/usr/bin/env bash
# Set up, then run the linter and the test suite (what CI runs): both tiers, the fast one
# (library and builder unit tests) and the production one (Snakemake runs, the full
# reproduction, SLURM, wheel install). `--fast` runs only the fast tier (a few minutes);
# other arguments go to pytest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
cd "$root"
ruff check src tests workflow/scripts benchmarks
if [[ "${1:-}" == "--fast" ]]; then
  shift
  python -m pytest -m "not slow and not production" "$@"
else
  python -m pytest "$@"
fi
