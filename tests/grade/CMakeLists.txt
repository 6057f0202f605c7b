# Tests of `shadercheck grade` (ctest -R '^grade\.'): unit tests of the grade
# layer, and end-to-end runs over the synthetic class of make_class.py.
add_executable(grade_unit_tests grade_unit_test.cpp)
target_link_libraries(grade_unit_tests PRIVATE sc_grade sc_core GTest::gtest_main)
target_compile_definitions(grade_unit_tests PRIVATE SC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(grade_unit_tests TEST_PREFIX "grade.unit." DISCOVERY_TIMEOUT 60)

set(GRADE_ENV "SHADERCHECK=$<TARGET_FILE:shadercheck-engine>;SOURCE_DIR=${CMAKE_SOURCE_DIR};MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache")
foreach(t class resume gradescope prairielearn memory handout chapters limits)
  add_test(NAME grade.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/grade_${t}.sh)
  set_tests_properties(grade.${t} PROPERTIES ENVIRONMENT "${GRADE_ENV}" TIMEOUT 120)
endforeach()
# grade.class checks that a hung shader is cut at its 2 s limit (2-3 s) and grades
# everything else under that limit too: sharing the two cores with other tests
# made its compiles and kills miss the limit.
set_tests_properties(grade.class PROPERTIES RUN_SERIAL TRUE)
# 17 students over the 18 cases of advanced-lighting.yaml, with an explain job per failing visible case.
set_tests_properties(grade.chapters PROPERTIES TIMEOUT 900)
# grade.limits sweeps five memory limits near the edge, each a grade run that a stalled
# driver can hold for a case's 10 s time limit.
set_tests_properties(grade.limits PROPERTIES TIMEOUT 300)
