leg_add_test(robot_test SOURCES robot_file_test.cpp robot_design_test.cpp params_file_test.cpp param_catalog_test.cpp LIBS GTest::gmock)
