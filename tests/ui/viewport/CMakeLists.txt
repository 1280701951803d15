# (leg_gl_test_environment: tests/ui/CMakeLists.txt)
# The viewport: camera math, picking, replay and video settings without OpenGL (any platform).
leg_add_test(viewport_test SOURCES camera_test.cpp replay_test.cpp viewport_test_main.cpp
             LIBS leggen::ui_viewport Qt6::Test OWN_MAIN)
add_dependencies(viewport_test leggen-cli)
# `leggen-cli replay --video` run without a display (it starts its own virtual X server).
leg_add_test(video_cli_test SOURCES video_cli_test.cpp viewport_test_main.cpp
             LIBS leggen::ui_viewport Qt6::Test OWN_MAIN PROPERTIES ${leg_gl_test_environment})
add_dependencies(video_cli_test leggen-cli)

# What needs real OpenGL runs under a virtual X server with Mesa's software renderer:
# rendering, camera changes, the window's viewport, offscreen frames and video files. One CTest
# entry (test discovery would have to run the binary without a display).
find_program(LEG_XVFB_RUN xvfb-run)
add_executable(viewport_gl_test viewport_gl_test.cpp ${PROJECT_SOURCE_DIR}/tests/ode_message_guard.cpp)
target_link_libraries(viewport_gl_test PRIVATE leggen::core leggen::ui leggen::ui_viewport Qt6::Test GTest::gtest)
target_include_directories(viewport_gl_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(viewport_gl_test PRIVATE LEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    LEG_CLI_PATH="$<TARGET_FILE:leggen-cli>")
leg_set_warnings(viewport_gl_test)
add_dependencies(viewport_gl_test leggen-cli)
if(LEG_XVFB_RUN)
  add_test(NAME viewport_gl_test
           COMMAND ${LEG_XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:viewport_gl_test>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(viewport_gl_test PROPERTIES TIMEOUT 120 ENVIRONMENT "TEST_TMPDIR=${LEG_TEST_TMPDIR}"
                       ${leg_gl_test_environment})
else()
  message(WARNING "xvfb-run not found (apt-get install xvfb xauth): the OpenGL viewport tests are not run")
endif()
