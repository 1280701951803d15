target_sources(leggen_core PRIVATE
  angles_gait.cpp
  ellipse_gait.cpp
  expressed_genome.cpp
  gait.cpp
  gait_pattern.cpp
  genome_file.cpp
  leg_geometry.cpp
  locus_gait.cpp)
