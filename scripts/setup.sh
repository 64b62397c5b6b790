#!/usr/bin/env bash
# Create ./.venv (if missing) and install servorepro with the pinned versions of constraints.txt.
# Sourced by reproduce.sh and test.sh; safe to run repeatedly (pip skips what is installed).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
py="${PYTHON:-python3.11}"
command -v "$py" >/dev/null 2>&1 || py=python3
if [ ! -x "$root/.venv/bin/python" ]; then
  "$py" -m venv "$root/.venv"
fi
stamp="$root/.venv/.servorepro-installed"
if [ ! -f "$stamp" ] || [ "$root/constraints.txt" -nt "$stamp" ] || [ "$root/pyproject.toml" -nt "$stamp" ]; then
  echo "setup: installing servorepro and the $(grep -c '==' "$root/constraints.txt") pinned" \
       "packages of constraints.txt into $root/.venv (first time: a few minutes)" >&2
  "$root/.venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
  "$root/.venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    -c "$root/constraints.txt" -e "$root[test]"
  touch "$stamp"
  echo "setup: done" >&2
fi
export PATH="$root/.venv/bin:$PATH"
# Matplotlib without a display; no user config leaking into figures.
export MPLBACKEND=Agg
# One BLAS thread per process: the matrices are small and Snakemake runs jobs in parallel,
# so multi-threaded BLAS only oversubscribes the cores (15x slower H-inf bisections seen).
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}"
export MKL_NUM_THREADS="${MKL_NUM_THREADS:-1}"
