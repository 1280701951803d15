# Tests of the ga area.
leg_add_test(ga_test SOURCES
  bound_penalty_test.cpp
  cma_es_test.cpp
  genome_test.cpp
  nsga2_test.cpp
  operators_test.cpp
  optimizer_settings_test.cpp
  optimizer_test.cpp
  pareto_test.cpp
  simple_ga_test.cpp)

# NSGA-II and the hypervolume against pagmo2's, only where pagmo is installed (Debian 12:
# libpagmo-dev, whose CMake package brings Boost and Eigen). The engine never links pagmo.
find_package(pagmo CONFIG QUIET)
if(pagmo_FOUND)
  message(STATUS "pagmo ${pagmo_VERSION} found: building the NSGA-II comparison test")
  leg_add_test(nsga2_pagmo_test SOURCES nsga2_pagmo_test.cpp LIBS Pagmo::pagmo)
else()
  message(STATUS "pagmo not found: the NSGA-II comparison test is not built")
endif()
