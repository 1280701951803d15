target_sources(leggen_core PRIVATE
  assert.cpp
  error.cpp
  rng.cpp
  sha256.cpp
  version.cpp)
