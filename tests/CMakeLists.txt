include(GoogleTest)

# Runner layer: the worker pool (isolation) and the case runner on a fake renderer.
add_executable(run_tests run/worker_pool_test.cpp run/case_runner_test.cpp run/golden_match_test.cpp)
target_link_libraries(run_tests PRIVATE sc_run GTest::gtest_main)
target_compile_definitions(run_tests PRIVATE SC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(run_tests TEST_PREFIX "run." DISCOVERY_TIMEOUT 60)

foreach(dir unit lint accuracy grade)
  add_subdirectory(${dir})
endforeach()

# End to end through the real CLI, OSMesa and the shipped files.
# Through the real front end, which execs shadercheck-engine for the rendering commands.
set(E2E_ENV "SHADERCHECK=$<TARGET_FILE:shadercheck>;SOURCE_DIR=${CMAKE_SOURCE_DIR};MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache;SHADERCHECK_CACHE_DIR=${CMAKE_BINARY_DIR}/shadercheck-cache")
foreach(t shipped_cases_pass order_independence broken_shaders hang_timeout case_file_errors bless_and_render reports cross_check interrupted_run)
  add_test(NAME e2e.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${t}.sh)
  set_tests_properties(e2e.${t} PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 300)
endforeach()

# Renderer backends: the shipped cases through --renderer osmesa and egl (same
# verdicts and bits), and on a GPU's EGL device (skipped, 77, where there is none).
# The whole suite runs on one backend with SHADERCHECK_RENDERER=egl (or osmesa) set
# for ctest: `auto` then means that backend, in every test that renders.
foreach(t renderer_backends renderer_gpu renderer_lint_mesa)
  add_test(NAME e2e.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${t}.sh)
  set_tests_properties(e2e.${t} PROPERTIES ENVIRONMENT "${E2E_ENV};RENDER_PROBE=$<TARGET_FILE:render_probe>"
                       TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()

# The engine loads libOSMesa and libEGL with dlopen (harness/render/gl_context.h): it
# must not link them, or a machine without OSMesa (Debian sid) could not start it.
# libGLX/libGLdispatch may show up in ldd through OpenImageIO -> OpenCV; the
# engine's own NEEDED entries must hold no GL library at all.
add_test(NAME render.engine_links_no_gl_library
         COMMAND sh -c "if ldd \"$1\" | grep -E 'libOSMesa|libEGL|libGL\\.so|libOpenGL'; then echo 'shadercheck-engine links a GL library'; exit 1; fi; if readelf -d \"$1\" | grep NEEDED | grep -i -E 'GL|OSMesa'; then echo 'shadercheck-engine needs a GL library itself'; exit 1; fi; echo ok"
                 sh $<TARGET_FILE:shadercheck-engine>)
