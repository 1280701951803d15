leg_add_test(charts_test SOURCES charts_test.cpp LIBS leggen::ui_charts OWN_MAIN)
add_subdirectory(workbench)
add_subdirectory(viewport)
