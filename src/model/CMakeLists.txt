sq_module(model DEPENDS core)
