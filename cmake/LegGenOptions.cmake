# Compile settings shared by every LegGen target, applied per target (not globally).

# leg_set_warnings(target): warnings on, and floating-point contraction off.
# Contraction (fused multiply-add) is off so that our arithmetic gives the same bits whatever the
# compiler decides to fuse: results must be reproducible from a seed on any machine.
function(leg_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
  # GCC 12 reports false -Warray-bounds / -Wrestrict inside libstdc++ when nlohmann/json (with
  # JSON_DIAGNOSTICS) builds values from strings (GCC bugs 105651, 107138); GCC 13 fixed them.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-restrict)
  endif()
  if(LEG_BUILD_FUZZERS)
    # The fuzz build (fuzz/, docs/fuzzing.md): every target instrumented for libFuzzer's coverage
    # and under ASan + UBSan, any undefined behaviour fatal; only the fuzz targets link libFuzzer.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  elseif(LEG_SANITIZE STREQUAL "thread")
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  elseif(LEG_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
