#!/usr/bin/env bash
# cea_sweep.sh: the CEA benchmark of issue 5: a 101-point friction sweep of the thesis rotor
# with two pads at about 50k DOF and a 60-mode real basis; prints the DOFs, the total wall
# time, the real modal solve's share, the zoom of the onsets, the load average and the peak
# memory.  Run by hand, not in CI:
#   bench/cea_sweep.sh [path/to/squeal [more squeal cea options, e.g. --set cea.merge_points=0]]
set -eu
SQUEAL=${1:-build/squeal}
[ $# -gt 0 ] && shift
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=$(mktemp -d)
load0=$(cut -d' ' -f1-3 /proc/loadavg)
/usr/bin/time -v "$SQUEAL" cea "$HERE/cea_50k.ini" --mu 0:0.6:101 --json --quiet "$@" \
  >"$OUT/cea.json" 2>"$OUT/time.txt"
load1=$(cut -d' ' -f1-3 /proc/loadavg)
python3 - "$OUT/cea.json" "$OUT/time.txt" "$load0" "$load1" "$(nproc)" <<'PY'
import json, re, sys
d = json.load(open(sys.argv[1]))
t = open(sys.argv[2]).read()
wall = re.search(r"Elapsed \(wall clock\) time.*: (.*)", t).group(1)
mem = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1))
user = float(re.search(r"User time \(seconds\): (.*)", t).group(1))
sys_ = float(re.search(r"System time \(seconds\): (.*)", t).group(1))
m, s = wall.split(":")[-2:]
wall_s = 60 * float(m) + float(s)
basis, sweep = d["time_s"]["real_modes"], d["time_s"]["sweep"]
zoom = d["time_s"].get("zoom", 0)
rest = wall_s - basis - sweep
print(f"dofs {d['dofs']}, basis {d['basis_modes']} modes, steps {len(d['steps'])}, "
      f"onsets {len(d['critical'])} ({len(d.get('merges', []))} zoomed)")
print(f"wall {wall_s:.2f} s = real modes {basis:.2f} s ({100 * basis / wall_s:.0f} %) + sweep "
      f"{sweep - zoom:.2f} s + zoom {zoom:.2f} s + model and output {rest:.2f} s; "
      f"cpu user {user:.1f} s sys {sys_:.1f} s; peak memory {mem / 1024:.0f} MB")
print(f"load average before {sys.argv[3]}, after {sys.argv[4]} ({sys.argv[5]} cores)")
print(f"critical_mu {d['critical_mu']} at {d['critical_frequency_hz']} Hz")
PY
rm -rf "$OUT"
