sq_module(plate DEPENDS core model LIBS PkgConfig::GSL)
