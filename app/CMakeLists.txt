# leggen-cli's commands live in app/cli/, one file each; they need the engine alone. The Qt work
# of two of them (report figures, replay videos) is done by leggen-render (app/render/), a program
# next to leggen-cli that runs the same commands with Qt hooks set (cli/qt_part.h).
add_library(leggen_cli_commands STATIC
  cli/args.cpp
  cli/batch_command.cpp
  cli/bench_command.cpp
  cli/cluster.cpp
  cli/evolve_command.cpp
  cli/genome_command.cpp
  cli/params_command.cpp
  cli/soak_command.cpp
  cli/progress.cpp
  cli/qt_part.cpp
  cli/replay_command.cpp
  cli/export_command.cpp
  cli/report_command.cpp
  cli/robot_argument.cpp
  cli/robustness_command.cpp
  cli/setup.cpp
  cli/simulate_command.cpp
  cli/validate_command.cpp
  cli/verify_command.cpp
  cli/worker_pool.cpp)
target_link_libraries(leggen_cli_commands PUBLIC leggen::core)
target_include_directories(leggen_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(leggen_cli_commands PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
leg_set_warnings(leggen_cli_commands)

# leggen-cli: the command line, and the program every walk worker runs. No Qt.
add_executable(leggen-cli cli/main.cpp)
target_link_libraries(leggen-cli PRIVATE leggen_cli_commands)
set_target_properties(leggen-cli PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
leg_set_warnings(leggen-cli)
# Under mpirun or srun, leggen-cli's ranks walk for rank 0 (cli/mpi_job.h): only where Open MPI
# was found; without it leggen-cli is the same program minus that.
if(MPI_CXX_FOUND)
  target_sources(leggen-cli PRIVATE cli/mpi_job.cpp)
  target_link_libraries(leggen-cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(leggen-cli PRIVATE LEG_HAS_MPI=1)
else()
  target_compile_definitions(leggen-cli PRIVATE LEG_HAS_MPI=0)
endif()

if(LEG_BUILD_UI)
  # leggen-render: report figures with the workbench's chart code (Qt Charts, offscreen) and
  # replay videos with the viewport's code (OpenGL, offscreen surface).
  add_executable(leggen-render render/main.cpp render/application.cpp render/report_figures.cpp
                              render/robustness_figures.cpp render/figure_writer.cpp
                              render/video.cpp)
  target_link_libraries(leggen-render PRIVATE leggen_cli_commands leggen::ui_charts leggen::ui_viewport)
  leg_set_warnings(leggen-render)
  # leggen-cli runs it from its own folder: build both whenever either is asked for.
  add_dependencies(leggen-cli leggen-render)

  # leggen: the desktop workbench (ui/workbench). Its walks run in leggen-cli worker processes,
  # found next to this executable.
  add_executable(leggen gui/main.cpp)
  target_link_libraries(leggen PRIVATE leggen::ui)
  leg_set_warnings(leggen)
  add_dependencies(leggen leggen-cli)
endif()
