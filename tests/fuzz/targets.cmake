# The fuzz targets and the libraries each links: one list for the libFuzzer build
# (tests/fuzz/CMakeLists.txt, -DSC_FUZZ=ON) and the replay executables of the test
# suite (tests/CMakeLists.txt). sc_fuzz_targets(FN) calls FN(name libraries...) for each.
function(sc_fuzz_targets fn)
  cmake_language(CALL ${fn} fuzz_case_loader sc_cases sc_core)
  cmake_language(CALL ${fn} fuzz_assignment_loader sc_grade sc_core)
  cmake_language(CALL ${fn} fuzz_result_codec sc_pool sc_core)
  cmake_language(CALL ${fn} fuzz_zip_reader sc_grade sc_core)
  cmake_language(CALL ${fn} fuzz_mesa_log sc_core)
  cmake_language(CALL ${fn} fuzz_parse_glsl sc_lint sc_core)
  cmake_language(CALL ${fn} fuzz_report_formats sc_report sc_core)
endfunction()
