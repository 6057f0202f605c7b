# Accuracy layer: unit tests of the mutator and the reference, and the four
# end-to-end checks of issue 4 (verify-golden, mutate, the corpus, a sweep smoke test).
add_executable(accuracy_tests mutator_test.cpp reference_test.cpp)
target_link_libraries(accuracy_tests PRIVATE sc_accuracy GTest::gtest_main)
target_compile_definitions(accuracy_tests PRIVATE SC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(accuracy_tests TEST_PREFIX "accuracy." DISCOVERY_TIMEOUT 60)

set(ACC_ENV "SHADERCHECK=$<TARGET_FILE:shadercheck-engine>;SOURCE_DIR=${CMAKE_SOURCE_DIR};MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache;SHADERCHECK_CACHE_DIR=${CMAKE_BINARY_DIR}/shadercheck-cache")
foreach(t verify_golden verify_golden_chapters mutate corpus sweep_smoke explain_determinism)
  add_test(NAME accuracy.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
  set_tests_properties(accuracy.${t} PROPERTIES ENVIRONMENT "${ACC_ENV}" TIMEOUT 300)
endforeach()
# The shipped suites now hold the three chapters after Materials: their mutants take minutes;
# the hand-written corpus has twice the items (issue 18), and 96 more since: ~8 minutes on 2 loaded cores.
set_tests_properties(accuracy.mutate PROPERTIES TIMEOUT 1200)
set_tests_properties(accuracy.corpus PROPERTIES TIMEOUT 1500)
set_tests_properties(accuracy.explain_determinism PROPERTIES TIMEOUT 900)
# run --explain (both stages, one stage, --watch) and grade name the student's line.
add_test(NAME accuracy.explain_paths COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/explain_paths.py)
set_tests_properties(accuracy.explain_paths PROPERTIES ENVIRONMENT "${ACC_ENV}" TIMEOUT 900)
# How often --explain names the true cause first (docs/GRADING.md), three ways: run with both
# stages, run with the mistaken stage, grade. The suite checks a fixed quarter of the own corpus
# (tests/accuracy/corpus, which the explainer was improved on: every 4th item by name) against the
# own corpus's bar: 90 % right first in each way, no wrong cause named alone, every named cause at a
# line of the student's own file. The full own and blind figures are measurements, not tests (~13 and
# ~11 minutes on 2 cores, three times over in CI): scripts/measure-explain makes them.
set(EXPLAIN_ACCURACY python3 ${CMAKE_CURRENT_SOURCE_DIR}/explain_accuracy.py
    --engine $<TARGET_FILE:shadercheck-engine> --source-dir ${CMAKE_SOURCE_DIR} -j 2)
add_test(NAME accuracy.explain_own_sample COMMAND ${EXPLAIN_ACCURACY} --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus
         --every 4 --min-right-first 0.9 --max-wrong-sure 0 --require-located)
set_tests_properties(accuracy.explain_own_sample PROPERTIES ENVIRONMENT "${ACC_ENV}" TIMEOUT 1800)
