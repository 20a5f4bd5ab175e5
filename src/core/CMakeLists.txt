sq_module(core LIBS PkgConfig::INIH PkgConfig::FFTW PkgConfig::GSL Threads::Threads)
