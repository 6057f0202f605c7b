# Scaling (docs/SCALING.md): the image module loaded on demand, run --watch,
# --shard K/N and merge, and a real Slurm cluster (ctest -R '^scale\.').
add_executable(scale_image_module_test image_module_test.cpp)
target_link_libraries(scale_image_module_test PRIVATE sc_image sc_core GTest::gtest_main)
gtest_discover_tests(scale_image_module_test TEST_PREFIX "scale.unit." DISCOVERY_TIMEOUT 60)

set(SCALE_ENV "SHADERCHECK=$<TARGET_FILE:shadercheck>;SOURCE_DIR=${CMAKE_SOURCE_DIR};MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache;SHADERCHECK_CACHE_DIR=${CMAKE_BINARY_DIR}/shadercheck-cache")
foreach(t image_module_lazy shard_merge_run grade_shard_merge)
  add_test(NAME scale.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
  set_tests_properties(scale.${t} PROPERTIES ENVIRONMENT "${SCALE_ENV}" TIMEOUT 300)
endforeach()
add_test(NAME scale.watch_mode COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/watch_mode.py)
set_tests_properties(scale.watch_mode PROPERTIES ENVIRONMENT "${SCALE_ENV}" TIMEOUT 300)
# Starts munged, slurmctld and slurmd of its own; exit 77 = skipped (not root, no Slurm).
add_test(NAME scale.slurm_grade COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_grade.sh)
set_tests_properties(scale.slurm_grade PROPERTIES ENVIRONMENT "${SCALE_ENV}" TIMEOUT 900 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE)
