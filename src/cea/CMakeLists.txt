sq_module(cea DEPENDS core plot fem plate LIBS PkgConfig::LAPACKE PkgConfig::OPENBLAS sq_suitesparse PkgConfig::ARPACK)
