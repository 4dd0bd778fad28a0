# The libFuzzer harnesses are built by fuzz/run_fuzzers.sh with clang (libFuzzer, ASan, UBSan),
# not by this build's compiler. CTest's fuzz_smoke builds them, replays fuzz/regressions/ and
# fuzzes each harness for a few seconds; it is skipped (exit 77) without clang and libFuzzer.
# Included from the top-level CMakeLists.txt when AG_BUILD_TESTS is on.
add_test(NAME fuzz_smoke
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh" 4)
set_tests_properties(fuzz_smoke PROPERTIES
  SKIP_RETURN_CODE 77
  TIMEOUT 1200
  ENVIRONMENT "FUZZ_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}")
