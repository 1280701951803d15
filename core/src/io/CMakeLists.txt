target_sources(leggen_core PRIVATE
  atomic_file.cpp
  fault_injection.cpp
  json_archive.cpp
  trajectory.cpp)
