#!/bin/sh
# dyn_bench.sh: build bench/dyn_bench.c against the static library of a build directory and run
# it on the supported thesis model.   bench/dyn_bench.sh [BUILD_DIR] [steps] [rounds]
set -e
B=${1:-build}
[ $# -gt 0 ] && shift
D=$(dirname "$0")
cc -O2 -fopenmp -I"$D/../include" "$D/dyn_bench.c" "$B/libsqueal.a" \
  -o "$B/dyn_bench" $(pkg-config --libs gsl lapacke openblas fftw3 plplot inih libcjson arpack) \
  -lcholmod -lumfpack -lsuitesparseconfig -lsundials_cvode -lsundials_nvecserial \
  -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lm
"$B/dyn_bench" "$D/../examples/dyn-thesis-4dof-supported.ini" "$@"
