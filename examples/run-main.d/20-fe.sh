#!/usr/bin/env bash
# 20-fe.sh SQUEAL OUTDIR: the thesis rotor as a 3-D solid (20-node bricks, ARPACK on
# CHOLMOD), shown by `make run` after the analytic table; about a second.
set -euo pipefail
squeal=$1
out=$2
here=$(dirname "$0")/..
echo "== squeal modes examples/thesis-rotor-fe.ini --method fe --count 10"
"$squeal" modes "$here/thesis-rotor-fe.ini" --method fe --count 10 --out "$out/fe"
