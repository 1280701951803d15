# leggen-cli: the headless command line. Its commands live in app/cli/, one file each.
add_executable(leggen-cli
  cli/args.cpp
  cli/batch_command.cpp
  cli/bench_command.cpp
  cli/evolve_command.cpp
  cli/genome_command.cpp
  cli/main.cpp
  cli/progress.cpp
  cli/replay_command.cpp
  cli/report_command.cpp
  cli/setup.cpp
  cli/simulate_command.cpp
  cli/validate_command.cpp
  cli/verify_command.cpp
  cli/worker_pool.cpp)
# The report draws its figures with the workbench's chart code (Qt Charts, offscreen); replay
# --video renders frames with the viewport's code (OpenGL, offscreen surface).
target_link_libraries(leggen-cli PRIVATE leggen::core leggen::ui_charts leggen::ui_viewport)
target_include_directories(leggen-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
leg_set_warnings(leggen-cli)

# leggen: the desktop workbench (ui/workbench). Its walks run in leggen-cli worker processes, found
# next to this executable.
add_executable(leggen gui/main.cpp)
target_link_libraries(leggen PRIVATE leggen::ui)
leg_set_warnings(leggen)
add_dependencies(leggen leggen-cli)
