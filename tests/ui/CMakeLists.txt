# Under AddressSanitizer, what draws with Mesa's OpenGL (the tests under xvfb-run) is not checked
# for leaks: Mesa's driver and libdbus leave allocations behind at exit (the driver is unloaded by
# then, so its frames cannot even be named for a suppression). Memory errors and undefined
# behaviour still fail.
set(leg_gl_test_environment)
if(LEG_SANITIZE AND NOT LEG_SANITIZE STREQUAL "thread")
  set(leg_gl_test_environment ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()

leg_add_test(charts_test SOURCES charts_test.cpp LIBS leggen::ui_charts OWN_MAIN)
add_subdirectory(workbench)
add_subdirectory(viewport)
