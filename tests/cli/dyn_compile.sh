# dyn_compile.sh: "squeal simulate" with the rk4 method gives the same answer whether the
# model's sliding equations are compiled (the default), evaluated generically
# (compile = off), or left generic because no compiler runs (SQUEAL_CC names none): the
# generic evaluation is the reference (tests/test_dyn_compile.c compares them step by step).
. "$(dirname "$0")/lib.bash"
export SQUEAL_CACHE_DIR="$SQ_TEST_TMP/cache"
command -v "${SQUEAL_CC:-cc}" >/dev/null 2>&1 || { echo "no C compiler: skipped"; exit 77; }
M="$EX/dyn-thesis-4dof-supported.ini"
S=(--set simulate.method=rk4 --set simulate.duration=300 --json)
keys='[d["classification"], d["period_s"], d["amplitude"], d["offset"], d["stick_fraction"]]'

run simulate "$M" "${S[@]}"
expect_rc 0 "compiled rk4"
compiled=$(json_get "$keys")
ls "$SQUEAL_CACHE_DIR"/slip-*.so >/dev/null 2>&1 || fail "the compiled model is cached"
[ "$(stat -c %a "$SQUEAL_CACHE_DIR")" = 700 ] || fail "the cache is private (mode 700)"
[ "$(json_get 'd["classification"]')" = "limit_cycle" ] || fail "thesis model: limit cycle"

run simulate "$M" "${S[@]}"
expect_rc 0 "rk4 from the cache"
[ "$(json_get "$keys")" = "$compiled" ] || fail "a cached build gives the same answer"

run simulate "$M" "${S[@]}" --set simulate.compile=off
expect_rc 0 "generic rk4"
[ "$(json_get "$keys")" = "$compiled" ] || fail "compile = off gives the compiled answer"

out=$(SQUEAL_CC=/nonexistent/cc "$SQUEAL" simulate "$M" "${S[@]}" 2>/dev/null)
[ "$(json_get "$keys")" = "$compiled" ] || fail "without a compiler the generic code answers"

run simulate "$M" --set simulate.compile=fast
expect_rc 2 "bad compile value"
expect_err "compile" "the message names the key"
finish
