# interrupt.sh: SIGINT or SIGTERM during a run stops it soon, says so, exits 128 + the
# signal (130, 143) and leaves no temporary file in the output directory, whether the
# signal comes during the analysis or while its files are being written.
. "$(dirname "$0")/lib.bash"
HAM="$EX/fd-hammer.ini"
set -m # job control: a background job keeps SIGINT (a script's jobs start ignoring it)

# interrupted SIG DELAY DIR ARGS...: start squeal, send SIG after DELAY s; sets $rc, $err,
# $elapsed (seconds from the signal to the exit)
interrupted() {
  local sig=$1 delay=$2 dir=$3
  shift 3
  "$SQUEAL" "$@" --out "$dir" >/dev/null 2>"$SQ_TEST_TMP/stderr" &
  local pid=$!
  sleep "$delay"
  kill -"$sig" "$pid" 2>/dev/null
  local t0=$SECONDS
  wait "$pid"
  rc=$?
  elapsed=$((SECONDS - t0))
  err=$(cat "$SQ_TEST_TMP/stderr")
  checks=$((checks + 1))
}
no_temporaries() {
  local left
  left=$(find "$1" -name '*.tmp*' 2>/dev/null)
  [ -z "$left" ] || fail "$2: temporary files left: $left"
}

# a long transient (10^7 steps), stopped during the analysis
LONG=(respond "$HAM" --set transient.duration=1)
interrupted INT 1 "$SQ_TEST_TMP/int" "${LONG[@]}"
expect_rc 130 "SIGINT"
expect_err "interrupted by SIGINT" "the run says it was interrupted"
[ "$elapsed" -le 10 ] || fail "SIGINT stops the run soon (took $elapsed s)"
no_temporaries "$SQ_TEST_TMP/int" "SIGINT"

interrupted TERM 1 "$SQ_TEST_TMP/term" "${LONG[@]}"
expect_rc 143 "SIGTERM"
expect_err "interrupted by SIGTERM" "the run says it was interrupted"
no_temporaries "$SQ_TEST_TMP/term" "SIGTERM"

# a sweep of simulations on two threads (40000 points)
SWEEP=(sweep "$EX/dyn-shin.ini" --vary "friction pad_disc.beta=0:0.1:200" --vary "damper cp.damping=0.1:0.1:200" --simulate --threads 2)
interrupted INT 1 "$SQ_TEST_TMP/sweep" "${SWEEP[@]}"
expect_rc 130 "SIGINT during a sweep"
expect_err "interrupted by SIGINT" "the sweep says it was interrupted"
[ "$elapsed" -le 10 ] || fail "SIGINT stops the sweep soon (took $elapsed s)"
no_temporaries "$SQ_TEST_TMP/sweep" "SIGINT during a sweep"

# a short run: the signal lands in the analysis, in the writing of its files or after the
# end; either the run finished (0) or it says it was interrupted, and never leaves a temporary
SHORT=(respond "$HAM" --set transient.duration=0.004)
for delay in 0.2 0.4 0.6 0.8 1.0 1.2; do
  interrupted INT "$delay" "$SQ_TEST_TMP/short-$delay" "${SHORT[@]}"
  case $rc in
    0) ;;
    130) expect_err "interrupted by SIGINT" "interrupted after $delay s" ;;
    *) fail "interrupted after $delay s: exit $rc; stderr: $err" ;;
  esac
  no_temporaries "$SQ_TEST_TMP/short-$delay" "interrupted after $delay s"
done
finish
