sq_module(plate DEPENDS core model plot LIBS PkgConfig::GSL)
