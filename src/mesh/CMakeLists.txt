sq_module(mesh DEPENDS core model)
