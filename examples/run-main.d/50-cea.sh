#!/usr/bin/env bash
# 50-cea.sh SQUEAL OUTDIR: complex eigenvalue analysis in `make run`: the two-DOF
# mode-coupling model from Matrix Market files (mu_c = 0.4 in closed form) and the thesis rotor
# squeezed by two pads on its coarse example mesh (4 x 36 x 1, about a second).  Prints the
# onsets and the merging real modes (the per-step table is in the CSV files); writes
# OUTDIR/cea-2dof/ and OUTDIR/cea-thesis-rotor/ (cea_*.csv, cea_frequency.png, cea_real.png,
# cea_merge.png, cea_merge_real.png).
set -euo pipefail
squeal=${1:-build/squeal}
out=${2:-out}
ex=$(cd "$(dirname "$0")/.." && pwd)
summary() { sed -n '/^ *track  *critical_mu/,$p'; }
echo "== squeal cea examples/cea-2dof.ini: two-DOF mode coupling, closed form mu_c = 0.4 at 251.65 Hz"
"$squeal" cea "$ex/cea-2dof.ini" --out "$out/cea-2dof" | summary
echo
echo "== squeal cea examples/cea-thesis-rotor.ini: thesis rotor with two pads, friction 0 to 0.6"
"$squeal" cea "$ex/cea-thesis-rotor.ini" --out "$out/cea-thesis-rotor" | summary
