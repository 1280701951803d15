# The robot exports checked by the tools robotics people read them with: check_urdf (Debian's
# liburdfdom-tools) and libsdformat (libsdformat-dev, through sdf_check here). Each part is built
# only where its tool is installed (scripts/packages.txt lists both); MuJoCo's check of the MJCF
# export is in tests/bench (it needs MuJoCo's library).
find_program(LEG_CHECK_URDF check_urdf)
find_package(sdformat12 QUIET)

set(_leg_export_defs "")
if(LEG_CHECK_URDF)
  list(APPEND _leg_export_defs LEG_CHECK_URDF="${LEG_CHECK_URDF}")
endif()
if(sdformat12_FOUND)
  add_executable(sdf_check sdf_check.cpp)
  target_link_libraries(sdf_check PRIVATE sdformat12::sdformat12)
  set_target_properties(sdf_check PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  leg_set_warnings(sdf_check)
  list(APPEND _leg_export_defs LEG_SDF_CHECK="$<TARGET_FILE:sdf_check>")
endif()
if(_leg_export_defs)
  leg_add_test(robot_export_tools_test SOURCES robot_export_tools_test.cpp)
  target_compile_definitions(robot_export_tools_test PRIVATE ${_leg_export_defs})
  if(TARGET sdf_check)
    add_dependencies(robot_export_tools_test sdf_check)
  endif()
endif()
