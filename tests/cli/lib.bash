# lib.bash: helpers of the command-line answer tests (sourced).  $SQUEAL is the built tool.
set -u
: "${SQUEAL:?SQUEAL must name the built squeal}"
: "${SQ_SOURCE_DIR:=.}"
: "${SQ_TEST_TMP:=$(mktemp -d)}"
rm -rf "$SQ_TEST_TMP"
mkdir -p "$SQ_TEST_TMP"
EX="$SQ_SOURCE_DIR/examples"
failures=0
checks=0

fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# run CMD...: runs squeal with the arguments; sets $rc, $out (stdout), $err (stderr).
run() {
  out=$("$SQUEAL" "$@" 2>"$SQ_TEST_TMP/stderr")
  rc=$?
  err=$(cat "$SQ_TEST_TMP/stderr")
  checks=$((checks + 1))
}

# expect_rc CODE WHAT
expect_rc() { [ "$rc" -eq "$1" ] || fail "$2: exit $rc, want $1; stderr: $err"; }
# expect_err TEXT WHAT: stderr contains TEXT
expect_err() { case "$err" in *"$1"*) ;; *) fail "$2: stderr lacks '$1'; got: $err" ;; esac; }
# expect_out TEXT WHAT: stdout contains TEXT
expect_out() { case "$out" in *"$1"*) ;; *) fail "$2: stdout lacks '$1'" ;; esac; }
# expect_no_dir DIR WHAT: nothing was written
expect_no_dir() { [ ! -e "$1" ] || fail "$2: $1 was written"; }

# config NAME TEXT: write a config file into the scratch directory, print its path.
config() { printf '%s\n' "$2" > "$SQ_TEST_TMP/$1"; echo "$SQ_TEST_TMP/$1"; }

# json_get EXPR: evaluate a Python expression on the JSON in $out (d = document).
json_get() { printf '%s' "$out" | python3 -c "import json,sys; d=json.load(sys.stdin); print($1)"; }

finish() {
  echo "$checks checks, $failures failed"
  [ "$failures" -eq 0 ]
  exit $?
}
