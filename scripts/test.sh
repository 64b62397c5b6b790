#!/usr/bin/env bash
# Set up, then run the linter and the test suite (what CI runs).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/setup.sh"
cd "$root"
ruff check src tests workflow/scripts benchmarks
python -m pytest "$@"
