sq_module(cea DEPENDS core model mesh fem sparse plot LIBS sq_suitesparse PkgConfig::ARPACK PkgConfig::LAPACKE PkgConfig::OPENBLAS)
