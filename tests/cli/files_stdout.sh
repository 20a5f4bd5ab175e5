# files_stdout.sh: what squeal prints must reach stdout: a full disc (/dev/full) behind
# --json, a table or --version is an error (exit 2, a message on stderr), not a success.
. "$(dirname "$0")/lib.bash"
[ -w /dev/full ] || { echo "no /dev/full: skipped"; exit 77; }

# full CMD...: run squeal with stdout on /dev/full; sets $rc and $err
full() {
  "$SQUEAL" "$@" >/dev/full 2>"$SQ_TEST_TMP/stderr"
  rc=$?
  err=$(cat "$SQ_TEST_TMP/stderr")
  checks=$((checks + 1))
}

full modes "$EX/thesis-rotor.ini" --json
expect_rc 2 "--json on a full disc"
expect_err "error writing the standard output" "the message says stdout failed"
full modes "$EX/thesis-rotor.ini"
expect_rc 2 "a table on a full disc"
full --version
expect_rc 2 "--version on a full disc"

# the same runs with a working stdout succeed
run modes "$EX/thesis-rotor.ini" --json
expect_rc 0 "--json"
finish
