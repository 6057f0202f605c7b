# libFuzzer targets (docs/SECURITY.md "Fuzzing"): built only in a clang build with
# -DSC_FUZZ=ON (scripts/fuzz makes one in build-fuzz/), where every library is
# compiled with coverage and AddressSanitizer/UBSan too.
include(${CMAKE_CURRENT_LIST_DIR}/targets.cmake)
function(sc_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
sc_fuzz_targets(sc_fuzz_target)
