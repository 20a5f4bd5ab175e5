# out_dir_empty.sh: an empty output directory (--out "" and --out=) is bad input, said as such
# (before, sq_make_dirs read past the end of the empty name).
. "$(dirname "$0")/lib.bash"
for form in '--out=' 'EMPTY'; do
  if [ "$form" = EMPTY ]; then
    run modes "$EX/thesis-rotor.ini" --out ""
  else
    run modes "$EX/thesis-rotor.ini" "$form"
  fi
  expect_rc 2 "modes $form"
  expect_err "an output directory name is empty" "modes $form"
  [ -z "$out" ] || fail "modes $form: no table printed before the error"
done
finish
