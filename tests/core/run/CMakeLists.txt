leg_add_test(run_test SOURCES evaluator_test.cpp evolution_run_test.cpp reference_check_test.cpp
  run_folder_test.cpp walk_watchdog_test.cpp folder_lock_test.cpp experiment_set_test.cpp batch_comparisons_test.cpp
  champion_file_test.cpp worker_protocol_test.cpp batch_queue_test.cpp walk_messages_test.cpp world_run_test.cpp
  robustness_test.cpp codesign_run_test.cpp tradeoff_test.cpp nsga2_run_test.cpp
  design_history_test.cpp
  LIBS GTest::gmock)
add_dependencies(run_test leggen-cli)
# What a run or batch will cost, and seeds as typed (the workbench's estimates and batch dialog).
leg_add_test(run_planning_test SOURCES seed_list_test.cpp run_estimate_test.cpp LIBS GTest::gmock)
