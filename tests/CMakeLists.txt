include(GoogleTest)

# Runner layer: the worker pool (isolation) and the case runner on a fake renderer.
add_executable(run_tests run/worker_pool_test.cpp run/case_runner_test.cpp run/golden_match_test.cpp run/sandbox_test.cpp)
target_link_libraries(run_tests PRIVATE sc_run GTest::gtest_main)
target_compile_definitions(run_tests PRIVATE SC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(run_tests TEST_PREFIX "run." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

foreach(dir unit lint accuracy grade scale lsp)
  add_subdirectory(${dir})
endforeach()
# ctest -L unit|lint|accuracy|grade: each folder's tests carry its label (a
# directory's LABELS apply to every test in it, discovered gtests included). The
# tests of this folder get theirs where they are added: run.* unit, e2e.* e2e,
# browser.* browser, ci.* ci, install.* install (the last three also e2e).
set_property(DIRECTORY unit PROPERTY LABELS unit)
set_property(DIRECTORY lint PROPERTY LABELS lint)
set_property(DIRECTORY accuracy PROPERTY LABELS accuracy)
set_property(DIRECTORY grade PROPERTY LABELS grade)
set_property(DIRECTORY lsp PROPERTY LABELS lsp)

# End to end through the real CLI, OSMesa and the shipped files.
# Through the real front end, which execs shadercheck-engine for the rendering commands.
set(E2E_ENV "SHADERCHECK=$<TARGET_FILE:shadercheck>;SOURCE_DIR=${CMAKE_SOURCE_DIR};MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache;SHADERCHECK_CACHE_DIR=${CMAKE_BINARY_DIR}/shadercheck-cache")
foreach(t shipped_cases_pass order_independence broken_shaders hang_timeout case_file_errors bless_and_render reports cross_check interrupted_run hostile_inputs cli_wiring report_encoding textures)
  add_test(NAME e2e.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${t}.sh)
  set_tests_properties(e2e.${t} PROPERTIES ENVIRONMENT "${E2E_ENV};BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 300 LABELS e2e)
endforeach()
# It measures wall time against a 1 s limit: beside other tests on a small machine
# the passing cases of its batch could outlast the limit too.
set_tests_properties(e2e.hang_timeout PROPERTIES RUN_SERIAL TRUE)

# The layers of docs/ARCHITECTURE.md: no include runs against its order.
add_test(NAME architecture.include_order COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/include_order_test.sh
                                                 ${CMAKE_SOURCE_DIR})
set_tests_properties(architecture.include_order PROPERTIES LABELS unit)

# Every fuzz target over its seeds and the inputs that once failed (tests/fuzz/corpus/),
# replayed through this build without libFuzzer: the regression test of what fuzzing
# found. Searching for new inputs under ASan and UBSan is scripts/fuzz's (its clang
# build of every library cost 10 minutes of each CI run; docs/SECURITY.md "Fuzzing").
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/targets.cmake)
add_library(sc_fuzz_replay_main OBJECT fuzz/replay_main.cpp)
function(sc_fuzz_replay name)
  add_executable(replay_${name} fuzz/${name}.cpp $<TARGET_OBJECTS:sc_fuzz_replay_main>)
  target_link_libraries(replay_${name} PRIVATE ${ARGN})
  set_target_properties(replay_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-replay)
endfunction()
sc_fuzz_targets(sc_fuzz_replay)
add_test(NAME fuzz.replay COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz --replay ${CMAKE_BINARY_DIR}/fuzz-replay)
set_tests_properties(fuzz.replay PROPERTIES TIMEOUT 600 LABELS fuzz)

# Where users look: the HTML report in headless chromium, CI and editor wiring, and
# the installed package (install prefix + find_package, the .deb). A test whose tool
# is missing exits 77 (SKIP) and says how to get it; scripts/deps.txt installs them.
set(WIRING_ENV "${E2E_ENV};BUILD_DIR=${CMAKE_BINARY_DIR}")
add_test(NAME browser.html_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/html_report.sh)
set_tests_properties(browser.html_report PROPERTIES ENVIRONMENT "${WIRING_ENV};SHOT_DIR=${CMAKE_BINARY_DIR}"
                     TIMEOUT 300 LABELS "browser;e2e" SKIP_RETURN_CODE 77)
foreach(t problem_matcher sarif action pre_commit)
  add_test(NAME ci.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/${t}.sh)
  set_tests_properties(ci.${t} PROPERTIES ENVIRONMENT "${WIRING_ENV}" TIMEOUT 300 LABELS "ci;e2e" SKIP_RETURN_CODE 77)
endforeach()
foreach(t downstream deb)
  add_test(NAME install.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/${t}.sh)
  set_tests_properties(install.${t} PROPERTIES ENVIRONMENT "${WIRING_ENV}" TIMEOUT 600 LABELS "install;e2e"
                       SKIP_RETURN_CODE 77)
endforeach()
# Both install into their own temporary trees, but cpack and `cmake --install` read the
# same build tree: one at a time.
set_tests_properties(install.downstream install.deb PROPERTIES RESOURCE_LOCK build_tree_install)

# Renderer backends: the shipped cases through --renderer osmesa and egl (same
# verdicts and bits), and on a GPU's EGL device (skipped, 77, where there is none).
# The whole suite runs on one backend with SHADERCHECK_RENDERER=egl (or osmesa) set
# for ctest: `auto` then means that backend, in every test that renders.
foreach(t renderer_backends renderer_gpu renderer_lint_mesa)
  add_test(NAME e2e.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${t}.sh)
  set_tests_properties(e2e.${t} PROPERTIES ENVIRONMENT "${E2E_ENV};RENDER_PROBE=$<TARGET_FILE:render_probe>"
                       TIMEOUT 300 LABELS e2e SKIP_RETURN_CODE 77)
endforeach()

# The engine loads libOSMesa and libEGL with dlopen (harness/render/gl_context.h): it
# must not link them, or a machine without OSMesa (Debian sid) could not start it.
# libGLX/libGLdispatch may show up in ldd through OpenImageIO -> OpenCV; the
# engine's own NEEDED entries must hold no GL library at all.
add_test(NAME render.engine_links_no_gl_library
         COMMAND sh -c "if ldd \"$1\" | grep -E 'libOSMesa|libEGL|libGL\\.so|libOpenGL'; then echo 'shadercheck-engine links a GL library'; exit 1; fi; if readelf -d \"$1\" | grep NEEDED | grep -i -E 'GL|OSMesa'; then echo 'shadercheck-engine needs a GL library itself'; exit 1; fi; echo ok"
                 sh $<TARGET_FILE:shadercheck-engine>)
