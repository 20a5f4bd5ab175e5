sq_module(fd DEPENDS core model plate LIBS PkgConfig::FFTW PkgConfig::LAPACKE PkgConfig::OPENBLAS sq_suitesparse OpenMP::OpenMP_C)
