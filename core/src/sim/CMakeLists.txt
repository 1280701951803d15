target_sources(leggen_core PRIVATE bench.cpp fitness.cpp terrain.cpp world_spec.cpp noise_envelope.cpp ode_runtime.cpp ode_world.cpp robot_body.cpp robot_pose.cpp start_height.cpp walk.cpp)
