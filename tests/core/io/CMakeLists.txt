# The JSON field lists shared by every file reader and writer (core/src/io/json_archive.h).
leg_add_test(io_test SOURCES json_archive_test.cpp LIBS GTest::gmock)
