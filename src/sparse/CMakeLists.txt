sq_module(sparse DEPENDS core LIBS sq_suitesparse PkgConfig::ARPACK PkgConfig::LAPACKE PkgConfig::OPENBLAS OpenMP::OpenMP_C Threads::Threads)
