leg_add_test(common_test SOURCES rng_test.cpp sha256_test.cpp)
