#!/bin/bash
# ema_bad_input.sh: bad test data is refused with exit 2, a message naming file and line, and
# nothing written: truncated UFF dataset, fewer values than promised, non-monotonic abscissa,
# a count that is not an integer or more than the file can hold, hammer CSV without force_n,
# a model order above what the band supports.
set -u
T="$SQ_TEST_TMP"; rm -rf "$T"; mkdir -p "$T"
fail=0
head58() { # ordinate type, count, spacing
  printf '    -1\n    58\nid\nid\nid\nid\nid\n'
  printf '    4         1    1         0       NONE         1   3       NONE         1   3\n'
  printf '%10d%10d%10d  1.00000E+00  1.00000E+00  0.00000E+00\n' "$1" "$2" "$3"
  printf '        18    0    0    0 Frequency            Hz\n'
  printf '        12    0    0    0 Acceleration         m/s^2\n'
  printf '        13    0    0    0 Force                N\n'
  printf '         0    0    0    0 NONE                 NONE\n'
}
{ head58 4 6 1; printf '  1.0E+00  2.0E+00  3.0E+00\n'; } > "$T/truncated.uff"
{ head58 4 6 1; printf '  1.0E+00  2.0E+00  3.0E+00\n    -1\n'; } > "$T/fewer.uff"
{ head58 4 3 0; printf '  1.0E+00  2.0E+00  3.0E+00  4.0E+00\n  2.5E+00  1.0E+00\n    -1\n'; } > "$T/nonmono.uff"
{ head58 6 999999999 1; printf '  1.0E+00  2.0E+00  3.0E+00\n    -1\n'; } > "$T/huge.uff"
{ head58 6 3 1; printf '  1.0E+00  2.0E+00  3.0E+00\n    -1\n'; } | sed '9s/^\(.\{10\}\)         3/\1       nan/' > "$T/nancount.uff"
printf 'time_s,acc_m_s2\n0,0\n0.001,1\n' > "$T/noforce.csv"
expect2() { # name, expected text, command...
  local name=$1 want=$2; shift 2
  local out="$T/out-$name"
  "$@" --out "$out" > "$T/$name.stdout" 2> "$T/$name.stderr"
  local rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL $name: exit $rc, want 2"; fail=1; fi
  if ! grep -q -- "$want" "$T/$name.stderr"; then
    echo "FAIL $name: message lacks '$want':"; cat "$T/$name.stderr"; fail=1; fi
  if [ -e "$out" ] && [ -n "$(ls -A "$out")" ]; then echo "FAIL $name: wrote $(ls "$out")"; fail=1; fi
}
expect2 truncated "dataset 58" "$SQUEAL" ema "$T/truncated.uff"
expect2 truncated_line "truncated.uff:14:" "$SQUEAL" ema "$T/truncated.uff"
expect2 fewer "fewer.uff:15: dataset 58: dataset ends after 3 of 6 values" "$SQUEAL" ema "$T/fewer.uff"
expect2 nonmono "not increasing" "$SQUEAL" ema "$T/nonmono.uff"
# A header declaring ~10^9 values in a few hundred bytes: refused at once, nothing allocated.
start=$(date +%s%N)
expect2 huge "huge.uff:13: dataset 58: record 7 (line 9) declares 999999999 values (1999999998 numbers), but only 35 bytes" "$SQUEAL" ema "$T/huge.uff"
[ $(( ($(date +%s%N) - start) / 1000000 )) -lt 1000 ] || { echo "FAIL huge: not refused within a second"; fail=1; }
expect2 nancount "nancount.uff:9: dataset 58: record 7: number of values nan: must be an integer in 1..1000000000" "$SQUEAL" ema "$T/nancount.uff"
expect2 noforce "missing column force_n" "$SQUEAL" frf "$T/noforce.csv"
UFF="$SQ_SHARED_DIR/data/pyuff-beam/pyuff_meas_points_frf58.uff"
if [ -f "$UFF" ]; then
  expect2 order "exceeds what the data support" "$SQUEAL" ema "$UFF" --fmin 1 --fmax 20 --order-max 40
fi
exit $fail
