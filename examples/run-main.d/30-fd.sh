#!/usr/bin/env bash
# 30-fd.sh SQUEAL OUTDIR: the finite-difference plate in `make run` (run by examples/run-main.sh):
# its modes of the hammer-test grid, and the thesis's 5 x 5 forced response (about 1 s).
set -euo pipefail
squeal=${1:-build/squeal}
out=${2:-out}
here=$(cd "$(dirname "$0")/.." && pwd)
echo "== squeal modes examples/fd-hammer.ini --method fd --count 6"
"$squeal" modes "$here/fd-hammer.ini" --method fd --count 6
echo
echo "== squeal respond examples/fd-thesis-5x5.ini --out $out/fd-thesis-5x5"
"$squeal" respond "$here/fd-thesis-5x5.ini" --out "$out/fd-thesis-5x5"
