cmake_minimum_required(VERSION 3.25)
project(LegGenWorkbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Evolving stable gaits for simulated legged robots")

option(LEG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LEG_BUILD_UI "Build the workbench window and the Qt part of the command line (figures, videos)" ON)
set(LEG_SANITIZE OFF CACHE STRING
    "Sanitizers: OFF, ON or address (AddressSanitizer + UndefinedBehaviorSanitizer), thread (ThreadSanitizer)")
set_property(CACHE LEG_SANITIZE PROPERTY STRINGS OFF ON address thread)
option(LEG_BUILD_FUZZERS "Build the libFuzzer targets of the file loaders (fuzz/, clang only; docs/fuzzing.md)" OFF)
if(LEG_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "LEG_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: no fuzz "
                  "targets are built (the preset fuzz uses clang-14)")
  set(LEG_BUILD_FUZZERS OFF)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(LegGenOptions)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
# Open MPI (optional): leggen-cli then also runs as the ranks of an MPI job (docs/cluster.md).
# The sanitizer presets leave it out: Open MPI's own allocations at exit are not ours to judge.
option(LEG_WITH_MPI "Build leggen-cli's MPI back end when Open MPI is found" ON)
if(LEG_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "MPI found: leggen-cli runs under mpirun and srun")
else()
  message(STATUS "MPI not found: leggen-cli without its MPI back end (install libopenmpi-dev)")
endif()

if(LEG_BUILD_UI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts Svg Test OpenGL OpenGLWidgets Concurrent)
  qt_standard_project_setup()
endif()

add_subdirectory(core)
if(LEG_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(packaging)

if(LEG_BUILD_UI)
  # The workbench window's throughput against headless (docs/benchmark.md).
  add_subdirectory(bench/workbench)
endif()

# The MuJoCo yardstick of the benchmark (docs/benchmark.md), only where MuJoCo is installed
# (Debian: libmujoco-dev, not in scripts/packages.txt; without it everything else builds as before).
find_package(mujoco CONFIG QUIET)
if(mujoco_FOUND)
  add_subdirectory(bench/mujoco)
endif()

if(LEG_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(LEG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
