leg_add_test(control_test
  SOURCES angles_gait_test.cpp ellipse_gait_test.cpp expressed_genome_test.cpp gait_pattern_test.cpp locus_gait_test.cpp
  LIBS GTest::gmock)
