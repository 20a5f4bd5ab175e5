sq_module(fem DEPENDS core plot plate LIBS sq_suitesparse PkgConfig::GSL PkgConfig::ARPACK PkgConfig::LAPACKE PkgConfig::OPENBLAS OpenMP::OpenMP_C)
