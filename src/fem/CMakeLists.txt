sq_module(fem DEPENDS core model mesh sparse LIBS sq_suitesparse PkgConfig::GSL OpenMP::OpenMP_C)
