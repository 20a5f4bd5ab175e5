sq_module(plot DEPENDS core LIBS PkgConfig::PLPLOT Threads::Threads)
