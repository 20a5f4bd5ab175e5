#!/usr/bin/env bash
# cea_sweep.sh: the CEA benchmark of issue 5: a 101-point friction sweep of the thesis rotor
# with two pads at about 50k DOF and a 60-mode real basis; prints the DOFs, the total wall
# time, the real modal solve's share and the peak memory.  Run by hand, not in CI:
#   bench/cea_sweep.sh [path/to/squeal]
set -eu
SQUEAL=${1:-build/squeal}
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=$(mktemp -d)
/usr/bin/time -v "$SQUEAL" cea "$HERE/cea_50k.ini" --mu 0:0.6:101 --json --quiet \
  >"$OUT/cea.json" 2>"$OUT/time.txt"
python3 - "$OUT/cea.json" "$OUT/time.txt" <<'PY'
import json, re, sys
d = json.load(open(sys.argv[1]))
t = open(sys.argv[2]).read()
wall = re.search(r"Elapsed \(wall clock\) time.*: (.*)", t).group(1)
mem = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1))
basis, sweep = d["time_s"]["real_modes"], d["time_s"]["sweep"]
print(f"dofs {d['dofs']}, basis {d['basis_modes']} modes, steps {len(d['steps'])}")
print(f"wall {wall} (library: real modes {basis:.2f} s + sweep {sweep:.2f} s; "
      f"real-mode share {100 * basis / (basis + sweep):.0f} %), peak memory {mem / 1024:.0f} MB")
print(f"critical_mu {d['critical_mu']} at {d['critical_frequency_hz']} Hz")
PY
rm -rf "$OUT"
