#!/bin/sh
# fd_bench.sh: build bench/fd_bench.c against the static library of a build directory and run it.
#   bench/fd_bench.sh [BUILD_DIR] [radial_nodes circumferential_nodes steps]
set -e
B=${1:-build}
[ $# -gt 0 ] && shift
cc -O2 -fopenmp -I"$(dirname "$0")/../include" "$(dirname "$0")/fd_bench.c" "$B/libsqueal.a" \
  -o "$B/fd_bench" $(pkg-config --libs gsl lapacke openblas fftw3 plplot inih libcjson arpack) \
  -lcholmod -lumfpack -lsuitesparseconfig -lsundials_cvode -lsundials_nvecserial \
  -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lm
"$B/fd_bench" "$@"
