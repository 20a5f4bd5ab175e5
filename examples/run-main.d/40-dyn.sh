#!/usr/bin/env bash
# 40-dyn.sh SQUEAL OUTDIR: the lumped friction models in `make run` (invoked by run-main.sh):
# stick-slip of the belt-driven oscillator, the stability of the thesis's four-dof model, its
# rk4 run through the model compiler, and a stability map over two parameters.
set -euo pipefail
squeal=$1
out=$2
here=$(dirname "$0")/..
echo "== squeal simulate examples/dyn-belt.ini (stick-slip on a belt: period 2D/v + (pi + 2 atan(v/(omega D)))/omega)"
"$squeal" simulate "$here/dyn-belt.ini" --out "$out/dyn-belt"
echo
echo "== squeal stability examples/dyn-thesis-4dof-supported.ini (thesis ch. 4, Figure 4.2 parameters)"
"$squeal" stability "$here/dyn-thesis-4dof-supported.ini"
echo
echo "== squeal simulate examples/dyn-thesis-4dof-supported.ini with rk4 (the model compiled to C, docs/theory-dyn.md)"
"$squeal" simulate "$here/dyn-thesis-4dof-supported.ini" --set simulate.method=rk4 \
  --set simulate.duration=2000
echo
echo "== squeal sweep examples/dyn-thesis-4dof-supported.ini over beta and c1 (a 21 x 11 stability map, boundary drawn)"
"$squeal" sweep "$here/dyn-thesis-4dof-supported.ini" --vary "friction pad_disc.beta=0:0.2:21" \
  --vary "damper c1.damping=0.01:0.5:11" --out "$out/dyn-sweep" --quiet
echo "map in $out/dyn-sweep/sweep.png, table in $out/dyn-sweep/sweep.csv"
