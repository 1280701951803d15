# The robot exports' tree and text (leggen/export/): frame, masses, inertias, names, files.
leg_add_test(export_test SOURCES robot_export_test.cpp)
