target_sources(leggen_core PRIVATE robot_model.cpp robot_design.cpp params.cpp param_catalog.cpp)
