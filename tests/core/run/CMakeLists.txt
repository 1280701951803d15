leg_add_test(run_test SOURCES evaluator_test.cpp evolution_run_test.cpp reference_check_test.cpp
  run_folder_test.cpp)
add_dependencies(run_test leggen-cli)
