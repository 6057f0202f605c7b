include(GoogleTest)

# Runner layer: the worker pool (isolation) and the case runner on a fake renderer.
add_executable(run_tests run/worker_pool_test.cpp run/case_runner_test.cpp run/golden_match_test.cpp)
target_link_libraries(run_tests PRIVATE sc_run GTest::gtest_main)
target_compile_definitions(run_tests PRIVATE SC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(run_tests TEST_PREFIX "run." DISCOVERY_TIMEOUT 60)

foreach(dir unit lint accuracy grade scale)
  add_subdirectory(${dir})
endforeach()

# End to end through the real CLI, OSMesa and the shipped files.
# Through the real front end, which execs shadercheck-engine for the rendering commands.
set(E2E_ENV "SHADERCHECK=$<TARGET_FILE:shadercheck>;SOURCE_DIR=${CMAKE_SOURCE_DIR};MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache;SHADERCHECK_CACHE_DIR=${CMAKE_BINARY_DIR}/shadercheck-cache")
foreach(t shipped_cases_pass order_independence broken_shaders hang_timeout case_file_errors bless_and_render reports cross_check interrupted_run hostile_inputs)
  add_test(NAME e2e.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${t}.sh)
  set_tests_properties(e2e.${t} PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 300)
endforeach()
