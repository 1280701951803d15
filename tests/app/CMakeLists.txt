leg_add_test(cli_test SOURCES cli_test.cpp batch_cli_test.cpp batch_queue_cli_test.cpp kill_points_test.cpp LIBS GTest::gmock)
add_dependencies(cli_test leggen-cli)
