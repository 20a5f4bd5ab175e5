sq_module(fem DEPENDS core model mesh sparse plot LIBS sq_suitesparse PkgConfig::GSL OpenMP::OpenMP_C)
