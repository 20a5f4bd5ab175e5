sq_module(ema DEPENDS core plot LIBS PkgConfig::FFTW PkgConfig::LAPACKE PkgConfig::OPENBLAS PkgConfig::GSL PkgConfig::CJSON)
