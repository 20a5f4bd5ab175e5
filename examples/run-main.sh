#!/usr/bin/env bash
# run-main.sh SQUEAL OUTDIR: the main example on the thesis rotor, as `make run` shows it.
set -euo pipefail
squeal=${1:-build/squeal}
out=${2:-out}
here=$(dirname "$0")
mkdir -p "$out"
echo "== squeal modes examples/thesis-rotor.ini --method analytic"
"$squeal" modes "$here/thesis-rotor.ini" --method analytic --count 10 --out "$out/analytic"
echo
echo "== squeal fit examples/thesis-rotor.ini --measured examples/thesis-measured.csv"
"$squeal" fit "$here/thesis-rotor.ini" --measured "$here/thesis-measured.csv" --out "$out/fit"
for extra in "$here"/run-main.d/*.sh; do
  [ -e "$extra" ] || continue
  echo
  bash "$extra" "$squeal" "$out"
done
echo
echo "outputs in $out/"
