# The workbench under the offscreen platform: forms, undo, the evolution controller and worker
# thread driving real runs in leggen-cli worker processes, and a screenshot for docs/.
leg_add_test(workbench_test SOURCES workbench_test.cpp runs_panel_test.cpp recent_files_test.cpp world_test.cpp
             workbench_test_main.cpp
             LIBS leggen::ui Qt6::Test OWN_MAIN)
add_dependencies(workbench_test leggen-cli)
# The window at 1280×800 on a high-DPI screen: the same test with every size doubled.
add_test(NAME WorkbenchTest.FitsAt1280By800OnAnyScale/scale2
         COMMAND workbench_test --gtest_filter=WorkbenchTest.FitsAt1280By800OnAnyScale
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(WorkbenchTest.FitsAt1280By800OnAnyScale/scale2 PROPERTIES
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2;TEST_TMPDIR=${LEG_TEST_TMPDIR}")
# Planning a run or a batch in the workbench: the estimate before Start, the batch dialog's seeds
# and overrides, parameter files and the settings kept between sessions, the video range.
leg_add_test(workbench_planning_test SOURCES planning_test.cpp workbench_test_main.cpp
             LIBS leggen::ui Qt6::Test GTest::gmock OWN_MAIN)
add_dependencies(workbench_planning_test leggen-cli)
# Following folders another process writes (a command-line batch or run beside the window).
leg_add_test(workbench_follow_test SOURCES follow_test.cpp workbench_test_main.cpp
             LIBS leggen::ui Qt6::Test GTest::gmock OWN_MAIN)
add_dependencies(workbench_follow_test leggen-cli)
# The Robustness panel: a champion on drawn worlds (as leggen-cli robustness), on worker processes.
leg_add_test(workbench_robustness_test SOURCES robustness_test.cpp workbench_test_main.cpp
             LIBS leggen::ui Qt6::Test GTest::gmock OWN_MAIN)
add_dependencies(workbench_robustness_test leggen-cli)
# Co-design in the workbench: design ranges in the Robot panel (undo, problems at their rows, saved
# and reopened) and the preview's ghosts of the smallest and largest designs. Offscreen here; under
# xvfb-run with QT_QPA_PLATFORM=xcb it also checks the ghosts' pixels (and takes the screenshot).
leg_add_test(workbench_design_test SOURCES design_test.cpp workbench_test_main.cpp
             LIBS leggen::ui Qt6::Test GTest::gmock OWN_MAIN)
# The same tests with OpenGL: the ghosts' pixels in the window's viewport.
find_program(LEG_XVFB_RUN xvfb-run)
if(LEG_XVFB_RUN)
  add_test(NAME workbench_design_gl_test
           COMMAND ${LEG_XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:workbench_design_test>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(workbench_design_gl_test PROPERTIES TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;TEST_TMPDIR=${LEG_TEST_TMPDIR}" ${leg_gl_test_environment})
endif()
# The speed–stability front in the window: the scatter's front, the hypervolume chart, a front
# point replayed, a co-design run's champion robot opened from the Runs panel.
leg_add_test(workbench_front_test SOURCES front_test.cpp workbench_test_main.cpp
             LIBS leggen::ui Qt6::Test GTest::gmock OWN_MAIN)
add_dependencies(workbench_front_test leggen-cli)
