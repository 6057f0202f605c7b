# Unit tests of the harness libraries (GoogleTest). Every test is registered with
# the prefix "unit." so `ctest -R '^unit\.'` runs exactly these.
set(SC_UNIT_DEFS SC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

function(sc_unit_test name)
  add_executable(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE ${SC_UNIT_DEFS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endfunction()

sc_unit_test(unit_case_loader_test case_loader_test.cpp)
target_link_libraries(unit_case_loader_test PRIVATE sc_cases sc_core GTest::gtest_main)
sc_unit_test(unit_find_case_files_test find_case_files_test.cpp)
target_link_libraries(unit_find_case_files_test PRIVATE sc_cases sc_core GTest::gtest_main)

sc_unit_test(unit_uniform_binder_test uniform_binder_test.cpp)
target_link_libraries(unit_uniform_binder_test PRIVATE sc_binding sc_cases sc_core GTest::gtest_main)
sc_unit_test(unit_binding_plan_test binding_plan_test.cpp)
target_link_libraries(unit_binding_plan_test PRIVATE sc_binding sc_cases sc_core GTest::gtest_main)

sc_unit_test(unit_compare_test compare_test.cpp render_compare_test.cpp)
target_link_libraries(unit_compare_test PRIVATE sc_image sc_render sc_binding sc_cases sc_core GTest::gtest_main)

sc_unit_test(unit_report_test report_test.cpp report_encoding_test.cpp)
target_link_libraries(unit_report_test PRIVATE sc_report sc_core nlohmann_json::nlohmann_json GTest::gtest_main)

sc_unit_test(unit_mesa_log_test mesa_log_test.cpp)
target_link_libraries(unit_mesa_log_test PRIVATE sc_render sc_core GTest::gtest_main)

sc_unit_test(unit_verdict_codec_test verdict_codec_test.cpp)
target_link_libraries(unit_verdict_codec_test PRIVATE sc_run sc_core GTest::gtest_main)

sc_unit_test(unit_glsl_lexer_test glsl_lexer_test.cpp)
target_link_libraries(unit_glsl_lexer_test PRIVATE sc_core GTest::gtest_main)

sc_unit_test(unit_wiring_test wiring_test.cpp)
target_link_libraries(unit_wiring_test PRIVATE sc_report sc_image sc_render sc_binding sc_cases sc_core GTest::gtest_main)

# Render layer: --renderer specs and backend choice (no GL), then each backend
# through the real libraries (skipped where a library is not installed).
sc_unit_test(unit_render_config_test render_config_test.cpp)
target_link_libraries(unit_render_config_test PRIVATE sc_glcontext sc_core GTest::gtest_main)

sc_unit_test(unit_render_backend_test render_backend_test.cpp)
target_link_libraries(unit_render_backend_test PRIVATE sc_run sc_render sc_glcontext sc_cases sc_core sc_gl_headers
                      GTest::gtest_main)

# What the e2e renderer tests ask about this machine's backends and EGL devices.
add_executable(render_probe render_probe.cpp)
target_link_libraries(render_probe PRIVATE sc_render sc_glcontext sc_binding sc_cases sc_core)

# The explainer's reading of a student's shader, its repairs and its phrases (no GL).
sc_unit_test(unit_explain_test explain_test.cpp repair_terms_test.cpp other_views_test.cpp)
target_link_libraries(unit_explain_test PRIVATE sc_explain GTest::gtest_main)
# Textures, camera values and angles in case files; generators and content keys; declared array sizes.
sc_unit_test(unit_case_values_test case_values_test.cpp)
target_link_libraries(unit_case_values_test PRIVATE sc_run sc_cases sc_core GTest::gtest_main)
