find_package(GTest REQUIRED)
include(GoogleTest)

# leg_add_test(name SOURCES a_test.cpp ... [LIBS extra-libs] [OWN_MAIN] [PROPERTIES p v ...]): one
# GoogleTest binary, its tests discovered into CTest (with the given CTest properties). Tests may
# include core internals (core/src). OWN_MAIN: the sources define main() (e.g. to create a
# QApplication first).
set(LEG_TEST_TMPDIR "${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY "${LEG_TEST_TMPDIR}")

function(leg_add_test name)
  cmake_parse_arguments(ARG "OWN_MAIN" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/ode_message_guard.cpp)
  if(NOT ARG_OWN_MAIN)
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
    # Tests of Qt-free code need none of Qt's code generators.
    set_target_properties(${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  endif()
  target_link_libraries(${name} PRIVATE leggen::core GTest::gtest ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/core/src
                                             ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    LEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LEG_CLI_PATH="$<TARGET_FILE:leggen-cli>"
    LEG_HAS_UI=$<BOOL:${LEG_BUILD_UI}>)
  leg_set_warnings(${name})
  # Each build folder's tests keep their scratch folders apart (GoogleTest's TempDir() reads
  # TEST_TMPDIR), so two builds' suites can run at once without clearing each other's files.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "TEST_TMPDIR=${LEG_TEST_TMPDIR}" ${ARG_PROPERTIES})
endfunction()

add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(export)
if(LEG_BUILD_UI)
  add_subdirectory(ui)
endif()
# The MuJoCo yardstick's model (bench/mujoco), only where MuJoCo was found.
if(TARGET leggen_mujoco_bench)
  add_subdirectory(bench)
endif()
