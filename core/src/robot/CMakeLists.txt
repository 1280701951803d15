target_sources(leggen_core PRIVATE robot_model.cpp params.cpp param_catalog.cpp)
