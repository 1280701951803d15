# leggen-workbench-bench (docs/benchmark.md): the workbench window's walks per second against
# `leggen-cli evolve`'s on the same run, and where the window's process spends its CPU.
add_executable(leggen-workbench-bench main.cpp)
target_link_libraries(leggen-workbench-bench PRIVATE leggen::ui)
target_compile_definitions(leggen-workbench-bench PRIVATE LEG_CLI_PATH="$<TARGET_FILE:leggen-cli>")
add_dependencies(leggen-workbench-bench leggen-cli)
leg_set_warnings(leggen-workbench-bench)
