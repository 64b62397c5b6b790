#!/usr/bin/env bash
# Set up, then run the linter and the test suite (what CI runs) in two tiers: the fast one
# (library and builder unit tests, on 2 processes) and the production one (the long
# cross-checks marked `heavy` on 2 processes, then Snakemake runs, the full reproduction,
# SLURM, wheel install one at a time: each uses the cores itself).
#   bash scripts/test.sh            both tiers
#   bash scripts/test.sh --fast     the fast tier only (the edit-test loop)
# Further arguments go to pytest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
cd "$root"
ruff check src tests benchmarks scripts
snakefmt --check Snakefile workflow/Snakefile workflow/rules
# snakemake --lint: every lint fails except "Specify a conda environment or container"
# (all rules run in the one pinned environment of pyproject.toml; see workflow/Snakefile).
lints="$(snakemake --lint 2>&1 || true)"
grep -q "^Lints for rule" <<<"$lints" || { echo "$lints" >&2; exit 1; }
if grep -E '^ +\* ' <<<"$lints" | grep -v "Specify a conda environment or container"; then
  echo "snakemake --lint found the lints above" >&2; exit 1
fi
fast=0
if [[ "${1:-}" == "--fast" ]]; then fast=1; shift; fi
tier() {  # pytest's status 5 ("no tests collected", e.g. a file of the other tier) is fine
  local rc=0
  python -m pytest "$@" || rc=$?
  [[ $rc == 0 || $rc == 5 ]] || exit $rc
}
echo "tests: fast tier" >&2
tier -m "not slow and not production and not heavy" -n 2 --dist loadfile "$@"
if [[ $fast == 0 ]]; then
  echo "tests: production tier, the long cross-checks" >&2
  tier -m "heavy and not production and not slow" -n 2 "$@"
  echo "tests: production tier, the workflow runs" >&2
  tier -m "production and not slow" "$@"
fi
