leg_add_test(sim_test SOURCES fitness_test.cpp walk_test.cpp physics_soundness_test.cpp noise_envelope_test.cpp joint_motor_test.cpp
             robot_pose_test.cpp
             LIBS PkgConfig::ODE)
# The determinism test runs leggen-cli in separate processes.
add_dependencies(sim_test leggen-cli)
# Its own binary: it replaces malloc to count allocations. Not under the sanitizers, whose
# allocator it would replace.
if(NOT LEG_SANITIZE)
  leg_add_test(allocation_test SOURCES allocation_test.cpp)
endif()
# Worlds: the world file, and the terrain's physics against closed forms.
leg_add_test(terrain_test SOURCES world_file_test.cpp terrain_test.cpp perturbation_test.cpp start_height_test.cpp LIBS PkgConfig::ODE)
