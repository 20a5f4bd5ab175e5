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

# a umask that lets the group write (002) still gives a private build, loaded
old_umask=$(umask); umask 002
SQUEAL_CACHE_DIR="$SQ_TEST_TMP/umask" run simulate "$M" "${S[@]}"
umask "$old_umask"
expect_err "compiled the model's sliding equations" "a build under umask 002 is loaded"
[ "$(stat -c %a "$SQ_TEST_TMP"/umask/slip-*.so)" = 700 ] || fail "the build is private (mode 700)"

# the cache loads nothing it has not checked: a planted object (its constructor would leave
# a mark) that others can write, that belongs to another user or that is a link, a cache
# that is a link or under a directory others can write, are refused with the reason, the
# generic evaluation answering
so=$(basename "$(ls "$SQUEAL_CACHE_DIR"/slip-*.so | head -1)")
mark="$SQ_TEST_TMP/constructor-ran"
printf '#include <stdio.h>\n__attribute__((constructor)) static void planted(void)\n{ FILE *f = fopen("%s", "w"); if (f) fclose(f); }\n' "$mark" > "$SQ_TEST_TMP/planted.c"
"${SQUEAL_CC:-cc}" -shared -fPIC -o "$SQ_TEST_TMP/planted.so" "$SQ_TEST_TMP/planted.c" || fail "planted object built"
# planted CASE: a fresh private cache holding the planted object as $so, prepared by CASE
planted() {
  rm -rf "$SQ_TEST_TMP/pc" "$mark"
  mkdir -m 700 "$SQ_TEST_TMP/pc"
  cp "$SQ_TEST_TMP/planted.so" "$SQ_TEST_TMP/pc/$so"
}
refused() { # WHY WHAT: the planted object did not run, the reason was given, same answer
  [ ! -e "$mark" ] || fail "$2: the planted object was loaded"
  expect_err "$1" "$2: the reason is given"
  [ "$(json_get "$keys")" = "$compiled" ] || fail "$2: the generic evaluation answers"
}
planted; chmod 666 "$SQ_TEST_TMP/pc/$so"
SQUEAL_CACHE_DIR="$SQ_TEST_TMP/pc" run simulate "$M" "${S[@]}"
refused "others can write it" "an object others can write"
if [ "$(id -u)" = 0 ]; then
  planted; chown 65534 "$SQ_TEST_TMP/pc/$so"; chmod 644 "$SQ_TEST_TMP/pc/$so"
  SQUEAL_CACHE_DIR="$SQ_TEST_TMP/pc" run simulate "$M" "${S[@]}"
  refused "belongs to another user" "an object of another user"
fi
planted; mv "$SQ_TEST_TMP/pc/$so" "$SQ_TEST_TMP/pc.so"; ln -s "$SQ_TEST_TMP/pc.so" "$SQ_TEST_TMP/pc/$so"
SQUEAL_CACHE_DIR="$SQ_TEST_TMP/pc" run simulate "$M" "${S[@]}"
refused "symbolic link" "an object that is a link"
planted; ln -sfn "$SQ_TEST_TMP/pc" "$SQ_TEST_TMP/pc-link"
SQUEAL_CACHE_DIR="$SQ_TEST_TMP/pc-link" run simulate "$M" "${S[@]}"
refused "symbolic link" "a cache that is a link"
mkdir -p -m 777 "$SQ_TEST_TMP/open"; planted; mv "$SQ_TEST_TMP/pc" "$SQ_TEST_TMP/open/pc"; chmod 777 "$SQ_TEST_TMP/open"
SQUEAL_CACHE_DIR="$SQ_TEST_TMP/open/pc" run simulate "$M" "${S[@]}"
refused "writable by others" "a cache under a directory others can write"

run simulate "$M" --set simulate.compile=fast
expect_rc 2 "bad compile value"
expect_err "compile" "the message names the key"
finish
