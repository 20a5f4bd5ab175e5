sq_module(core LIBS PkgConfig::INIH PkgConfig::FFTW Threads::Threads)
