# Layers, each a static library with only the dependencies it needs:
#   sc_core   diagnostics, exit statuses, rule ids, the GLSL type model, tolerance data,
#             plain images, digests (libxxhash only)
#   sc_cases  YAML case files -> CaseSpec (the only user of yaml-cpp)
#   sc_lint   glslang-based linter (the only user of glslang)
#   sc_glcontext GL contexts: OSMesa and EGL, loaded with dlopen (no GL library linked)
#   sc_render Renderer interface and the GL renderer over a context (the only user of GL calls)
#   sc_image  PNG/EXR I/O and comparison ; OpenImageIO only in the module
#             shadercheck-image.so, loaded on first use (image/image_module.h)
#   sc_run    running cases: the case runner and the forked worker pool
#   sc_gradebook grade's data model (plain data)
#   sc_report every report format (report/report.h), for run, lint and grade
#   sc_lsp    `shadercheck lsp`, the language server (lsp/CMakeLists.txt): above run,
#             report, lint and explain; in the engine, which has the workers
# Two executables: `shadercheck` (CLI; lints in-process, links no image or GL
# library so an editor's lint-on-save stays cheap) and `shadercheck-engine`
# (run, bless, render; `shadercheck` execs it for those commands).

add_library(sc_core STATIC
  core/diagnostic.cpp
  core/text_util.cpp
  core/tolerance.cpp
  core/mesa_log.cpp
  core/digest.cpp
  core/verdict.cpp
  core/requirement.cpp
  core/file_walk.cpp
  core/glsl_lexer.cpp
  core/glsl_type.cpp
  core/diagnostic_json.cpp
  core/unsaved_files.cpp
  core/fd_io.cpp

  core/terminal.cpp
  core/progress.cpp
  core/github.cpp
  core/shard.cpp)
target_include_directories(sc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sc_core PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::XXHASH)

add_library(sc_cases STATIC
  cases/yaml_reader.cpp
  cases/case_loader.cpp
  cases/case_values.cpp)
# yaml-cpp is public for the loaders that build on cases/yaml_reader.h (assignments).
target_link_libraries(sc_cases PUBLIC sc_core yaml-cpp::yaml-cpp)

# The GL context backends, loaded at run time (render/gl_context.h). Apart from
# sc_render so that `lint --mesa` compiles through the same contexts without
# linking the renderer; neither links a GL library.
# Each backend's file (render/gl_backends.h) is compiled either way: without its
# headers it says "this build has no ... backend".
add_library(sc_glcontext STATIC
  render/gl_library.cpp
  render/gl_context.cpp
  render/renderer_spec.cpp
  render/osmesa_context.cpp
  render/egl_context.cpp)
target_link_libraries(sc_glcontext PUBLIC sc_core PRIVATE sc_gl_headers ${CMAKE_DL_LIBS})
if(OSMESA_FOUND)
  target_link_libraries(sc_glcontext PRIVATE sc_osmesa_headers)
  target_compile_definitions(sc_glcontext PRIVATE SC_HAVE_OSMESA)
endif()
if(EGL_FOUND)
  target_link_libraries(sc_glcontext PRIVATE sc_egl_headers)
  target_compile_definitions(sc_glcontext PRIVATE SC_HAVE_EGL)
endif()

add_subdirectory(lint)
# lint --mesa compiles through the renderer's own context and calls
# (render/driver_compiler.h): loaded with dlopen, so `shadercheck` links no GL.
target_link_libraries(sc_lint PRIVATE sc_render)

# Matching case values to a program's uniforms needs no GL: kept apart so the
# linter (--cases) can check bindings without linking a renderer.
add_library(sc_binding STATIC
  render/uniform_binder.cpp
  render/binding_plan.cpp
  render/uniform_arrays.cpp)
target_link_libraries(sc_binding PUBLIC sc_core sc_cases)

add_library(sc_render STATIC
  render/scene.cpp
  render/cube_mesh.cpp
  render/gl_functions.cpp
  render/gl_program.cpp
  render/gl_renderer.cpp
  render/driver_compiler.cpp
  render/make_renderer.cpp)
# GL headers for types and constants only: every call goes through GlFunctions.
target_link_libraries(sc_render PUBLIC sc_core sc_cases sc_binding sc_glcontext PRIVATE glm::glm sc_gl_headers)

add_library(sc_image STATIC
  image/image_io.cpp
  image/image_module.cpp
  image/compare.cpp)
target_link_libraries(sc_image PUBLIC sc_core PRIVATE ${CMAKE_DL_LIBS})
# OpenImageIO lives in a module loaded with dlopen on the first image file read or
# written (image/image_module.h): linked into the engine it cost ~170-230 ms per
# process start, paid even by runs that never decode an image. Built beside the
# executables, where image_module.cpp looks for it; whatever links sc_image gets it built.
add_library(shadercheck-image MODULE image/oiio_module.cpp)
target_include_directories(shadercheck-image PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadercheck-image PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(shadercheck-image PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(sc_image shadercheck-image)

# The result model (CaseResult) of the run layer, apart so that reports and the
# lint-only front end can use it without linking a renderer or image code.
add_library(sc_result STATIC
  run/case_result.cpp)
target_link_libraries(sc_result PUBLIC sc_core)

# grade's data model (gradebook/): plain data grade/ produces and report/ formats.
add_library(sc_gradebook STATIC
  gradebook/assignment.cpp)
target_link_libraries(sc_gradebook PUBLIC sc_core sc_cases sc_result)

# Every report format (report/report.h: one file per format, one row in
# report_formats.cpp), for run, bless, merge, lint and grade.
add_library(sc_report STATIC
  report/report_formats.cpp
  report/result_json.cpp
  report/json.cpp
  report/junit.cpp
  report/sarif.cpp
  report/github.cpp
  report/text.cpp
  report/html.cpp
  report/console.cpp
  report/rule_list.cpp
  report/grade_outputs.cpp
  report/prairielearn.cpp
  report/student_report.cpp)
target_link_libraries(sc_report PUBLIC sc_core sc_result sc_gradebook nlohmann_json::nlohmann_json)

# The worker pool, its message codec and interrupts: no renderer, no images, so
# the lint-only front end can isolate its work in workers too.
add_library(sc_pool STATIC
  run/worker_pool.cpp
  run/interrupt.cpp
  run/result_codec.cpp)
target_link_libraries(sc_pool PUBLIC sc_core sc_result)

add_library(sc_run STATIC
  run/draw_case.cpp
  run/textures.cpp
  run/case_images.cpp
  run/case_runner.cpp
  run/golden_digests.cpp
  run/golden_match.cpp
  run/worker_setup.cpp
  run/sandbox.cpp
  run/batch.cpp
  run/lint_cache.cpp
  run/watch.cpp)
target_link_libraries(sc_run PUBLIC sc_core sc_result sc_pool sc_cases sc_render sc_image sc_lint
                             PRIVATE PkgConfig::SECCOMP)

add_executable(shadercheck
  cli/main.cpp
  cli/command_table.cpp
  cli/cmd_lint.cpp)
target_link_libraries(shadercheck PRIVATE sc_core sc_lint sc_report CLI11::CLI11)

add_executable(shadercheck-engine
  cli/engine_main.cpp
  cli/command_table.cpp
  cli/batch_cli.cpp
  cli/cmd_run.cpp
  cli/cmd_bless.cpp
  cli/cmd_render.cpp)
target_link_libraries(shadercheck-engine PRIVATE sc_run sc_report CLI11::CLI11)
target_compile_definitions(shadercheck PRIVATE SHADERCHECK_VERSION="${PROJECT_VERSION}")
target_compile_definitions(shadercheck-engine PRIVATE SHADERCHECK_VERSION="${PROJECT_VERSION}")

# Later layers: each folder's CMakeLists.txt defines its library and adds its
# command sources to shadercheck-engine (target_sources + target_link_libraries).
add_subdirectory(accuracy)
add_subdirectory(explain)
add_subdirectory(grade)
add_subdirectory(lsp)
