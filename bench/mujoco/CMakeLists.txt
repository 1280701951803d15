# The MuJoCo yardstick (docs/benchmark.md): built only when MuJoCo is found (Debian's
# libmujoco-dev, 2.2); the top-level CMakeLists.txt adds this folder then.

# Debian's mujoco::mujoco names /usr/include/libqhull_r/ among its include directories, which
# exists only with libqhull-dev (not needed: MuJoCo's public headers do not include qhull), and
# CMake refuses a missing one. Keep the directories that exist.
get_target_property(_leg_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(_leg_mujoco_includes)
  set(_leg_kept "")
  foreach(_dir IN LISTS _leg_mujoco_includes)
    if(EXISTS "${_dir}")
      list(APPEND _leg_kept "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_leg_kept}")
endif()

add_library(leggen_mujoco_bench STATIC export_cross_check.cpp mjcf_model.cpp mujoco_walk.cpp)
target_include_directories(leggen_mujoco_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(leggen_mujoco_bench PUBLIC leggen::core mujoco::mujoco)
leg_set_warnings(leggen_mujoco_bench)
set_target_properties(leggen_mujoco_bench PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

add_executable(leggen-mujoco-bench main.cpp)
target_link_libraries(leggen-mujoco-bench PRIVATE leggen_mujoco_bench nlohmann_json::nlohmann_json)
leg_set_warnings(leggen-mujoco-bench)
set_target_properties(leggen-mujoco-bench PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# leggen-export-check: the MJCF export loaded in MuJoCo against our model and walk (docs/export.md).
add_executable(leggen-export-check export_check_main.cpp)
target_link_libraries(leggen-export-check PRIVATE leggen_mujoco_bench nlohmann_json::nlohmann_json)
leg_set_warnings(leggen-export-check)
set_target_properties(leggen-export-check PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
