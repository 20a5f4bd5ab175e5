# public_headers.sh: the installed API is the public headers alone: each compiles by itself
# with only `pkg-config --cflags squeal` (no third-party header, type or handle in them: the
# user needs none of squeal's dependencies to build against it), and libsqueal.so exports
# exactly the functions and data those headers declare (everything else is hidden).
. "$(dirname "$0")/lib.bash"
build=$(dirname "$SQUEAL")
prefix="$SQ_TEST_TMP/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null || { fail "cmake --install"; finish; }
pc=$(find "$prefix" -name squeal.pc | head -n 1)
[ -n "$pc" ] || { fail "squeal.pc installed"; finish; }
export PKG_CONFIG_PATH=$(dirname "$pc")
cflags=$(pkg-config --cflags squeal)
headers=("$prefix"/include/squeal/*.h)
[ "${#headers[@]}" -ge 11 ] || fail "one public header per module (found ${#headers[@]})"
for h in "${headers[@]}"; do
  name=$(basename "$h")
  checks=$((checks + 1))
  printf '#include <squeal/%s>\nint main(void) { return 0; }\n' "$name" |
    cc -std=c11 -Wall -Wextra -Werror -pedantic -fsyntax-only -x c - $cflags 2>"$SQ_TEST_TMP/cc.err" ||
    fail "$name compiles alone with pkg-config --cflags squeal: $(cat "$SQ_TEST_TMP/cc.err")"
  checks=$((checks + 1))
  third=$(grep -nE '#include <(cholmod|umfpack|SuiteSparse|fftw3|cjson|plplot|arpack|gsl|lapacke|cblas|omp|ini|cvode|sundials|nvector|sunmatrix|mpi)|\b(cholmod_|umfpack_|fftw_|cJSON|PLFLT|PLINT|gsl_|N_Vector|SUNContext|MPI_Comm)' "$h")
  [ -z "$third" ] || fail "$name names a third-party type or header: $third"
  checks=$((checks + 1))
  # void * only as callback user data and in the allocation family (sq_free_all included)
  handles=$(grep -nE 'void \*' "$h" | grep -vE 'void \*user|void \*sq_(malloc|calloc|realloc)|void \*block|void \*const')
  [ -z "$handles" ] || fail "$name has an untyped handle: $handles"
done
# Every symbol libsqueal.so exports is declared in a public header, and the library exports
# no private helper.
lib=$(find "$prefix" -name 'libsqueal.so' | head -n 1)
[ -n "$lib" ] || { fail "libsqueal.so installed"; finish; }
cat "${headers[@]}" > "$SQ_TEST_TMP/all.h"
exported=$(nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBR]$/ {print $3}' | sort -u)
count=0
for s in $exported; do
  count=$((count + 1))
  grep -qE "\b$s\b" "$SQ_TEST_TMP/all.h" || fail "libsqueal.so exports $s, which no public header declares"
done
checks=$((checks + 1))
[ "$count" -gt 50 ] || fail "libsqueal.so exports the public API ($count symbols)"
finish
