sq_module(plate DEPENDS core LIBS PkgConfig::GSL PkgConfig::LAPACKE PkgConfig::OPENBLAS PkgConfig::FFTW sq_suitesparse OpenMP::OpenMP_C)
