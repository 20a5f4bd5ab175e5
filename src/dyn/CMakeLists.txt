sq_module(dyn DEPENDS core plot LIBS sq_sundials PkgConfig::FFTW PkgConfig::LAPACKE PkgConfig::OPENBLAS OpenMP::OpenMP_C PkgConfig::GSL)
