#!/bin/sh
# fd_bench.sh: build bench/fd_bench.c against the static library of a build directory and run it.
#   bench/fd_bench.sh [BUILD_DIR] [radial_nodes circumferential_nodes steps [snapshots]]
# FD_BENCH_CFLAGS="-O3 -march=native" recompiles the FD sources (src/fd/*.c) with those
# flags for this benchmark only (their objects then replace the library's); unset, the bench
# times the library exactly as built (the project's default -O2).
set -e
B=${1:-build}
[ $# -gt 0 ] && shift
S="$(dirname "$0")/.."
EXTRA=
OUT="$B/fd_bench"
if [ -n "$FD_BENCH_CFLAGS" ]; then
  SS=$(sed -n 's/^SUITESPARSE_INCLUDE_DIR:[A-Z]*=//p' "$B/CMakeCache.txt")
  EXTRA="-I$S/src -I$S/src/fd -I$S/src/core -I$SS -D_DEFAULT_SOURCE $S/src/fd/*.c"
  OUT="$B/fd_bench_tuned"
fi
# shellcheck disable=SC2086,SC2046 # word splitting of the flag and library lists is intended
cc -std=c11 -O2 $FD_BENCH_CFLAGS -fopenmp -I"$S/include" "$S/bench/fd_bench.c" $EXTRA "$B/libsqueal.a" \
  -o "$OUT" $(pkg-config --libs gsl lapacke openblas fftw3 plplot inih libcjson arpack) \
  -lcholmod -lumfpack -lsuitesparseconfig -lsundials_cvode -lsundials_nvecserial \
  -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lm
echo "built $OUT with: -O2 ${FD_BENCH_CFLAGS:-(library as built)}"
"$OUT" "$@"
