#!/usr/bin/env bash
# 40-dyn.sh SQUEAL OUTDIR: the lumped friction models in `make run` (invoked by run-main.sh):
# stick-slip of the belt-driven oscillator, and the stability of the thesis's four-dof model.
set -euo pipefail
squeal=$1
out=$2
here=$(dirname "$0")/..
echo "== squeal simulate examples/dyn-belt.ini (stick-slip on a belt: period 2D/v + (pi + 2 atan(v/(omega D)))/omega)"
"$squeal" simulate "$here/dyn-belt.ini" --out "$out/dyn-belt"
echo
echo "== squeal stability examples/dyn-thesis-4dof-supported.ini (thesis ch. 4, Figure 4.2 parameters)"
"$squeal" stability "$here/dyn-thesis-4dof-supported.ini"
