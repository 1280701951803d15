# libFuzzer targets of the engine's file loaders (docs/fuzzing.md), one per format. Built only
# with clang and LEG_BUILD_FUZZERS (the preset fuzz); leg_set_warnings instruments leggen_core
# for coverage (-fsanitize=fuzzer-no-link) under ASan + UBSan in that build. scripts/fuzz.sh
# builds and runs them.
set(LEG_FUZZERS robot params set_override genome champion run_folder experiment_set worker_protocol world)

add_custom_target(leggen_fuzzers)
foreach(name IN LISTS LEG_FUZZERS)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE leggen::core)
  # The worker protocol's header is internal to the engine (core/src).
  target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  target_compile_definitions(${name}_fuzzer PRIVATE LEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  leg_set_warnings(${name}_fuzzer)
  target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name}_fuzzer PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  add_dependencies(leggen_fuzzers ${name}_fuzzer)
endforeach()
