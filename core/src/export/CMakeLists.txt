target_sources(leggen_core PRIVATE joint_trajectory.cpp mjcf_export.cpp robot_export.cpp robot_tree.cpp sdf_export.cpp urdf_export.cpp)
