sq_module(dyn DEPENDS core plot LIBS ${CMAKE_DL_LIBS} sq_sundials PkgConfig::LAPACKE PkgConfig::OPENBLAS OpenMP::OpenMP_C PkgConfig::GSL)
# The integrators' inner loop (dense M^-1 K x products of runtime size) gains from -O3's
# unrolling and vectorisation (bench/dyn_bench.c).
set_source_files_properties(rk4.c cvode.c PROPERTIES COMPILE_OPTIONS "-O3")
