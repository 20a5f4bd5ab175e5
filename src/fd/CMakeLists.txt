sq_module(fd DEPENDS core model plate plot LIBS PkgConfig::FFTW PkgConfig::LAPACKE PkgConfig::OPENBLAS sq_suitesparse OpenMP::OpenMP_C)
