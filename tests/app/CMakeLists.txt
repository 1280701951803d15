leg_add_test(cli_test SOURCES cli_test.cpp batch_cli_test.cpp batch_queue_cli_test.cpp kill_points_test.cpp world_cli_test.cpp
             robustness_cli_test.cpp codesign_cli_test.cpp
             LIBS GTest::gmock)
add_dependencies(cli_test leggen-cli)

# leggen-cli under mpirun, where Open MPI was found (leggen-cli then has its MPI back end).
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  leg_add_test(mpi_cli_test SOURCES mpi_cli_test.cpp LIBS GTest::gmock)
  target_compile_definitions(mpi_cli_test PRIVATE LEG_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_cli_test leggen-cli)
endif()

# The report's speed-stability fronts: fronts.csv and the fronts figures.
leg_add_test(report_fronts_test SOURCES report_fronts_test.cpp LIBS GTest::gmock)
add_dependencies(report_fronts_test leggen-cli)
