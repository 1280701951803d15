target_sources(leggen_core PRIVATE batch_report.cpp batch.cpp folder_lock.cpp run_folder.cpp experiment_set.cpp champion_file.cpp evolution_run.cpp reference_check.cpp process_pool_evaluator.cpp walk_watchdog.cpp serial_evaluator.cpp worker_protocol.cpp)
target_sources(leggen_core PRIVATE run_estimate.cpp seed_list.cpp)
