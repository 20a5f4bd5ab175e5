sq_module(core LIBS PkgConfig::INIH PkgConfig::CJSON)
