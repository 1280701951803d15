# leggen_core: the engine. Depends on ODE, Eigen, nlohmann/json and the standard library; no Qt.
add_library(leggen_core STATIC)
add_library(leggen::core ALIAS leggen_core)

target_include_directories(leggen_core
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(leggen_core
  PUBLIC  Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::ODE Threads::Threads)
# JSON_DIAGNOSTICS adds the JSON path of a bad value to nlohmann/json's own messages.
target_compile_definitions(leggen_core PUBLIC JSON_DIAGNOSTICS=1
  PRIVATE LEGGEN_VERSION="${PROJECT_VERSION}")
leg_set_warnings(leggen_core)
# No Qt here: keep Qt's code generators (on project-wide for ui/) off this target.
set_target_properties(leggen_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# Each area lists its own sources (target_sources on leggen_core).
add_subdirectory(src/common)
add_subdirectory(src/io)
add_subdirectory(src/robot)
add_subdirectory(src/sim)
add_subdirectory(src/control)
add_subdirectory(src/kinematics)
add_subdirectory(src/ga)
add_subdirectory(src/run)
add_subdirectory(src/stats)
add_subdirectory(src/replay)
add_subdirectory(src/export)
