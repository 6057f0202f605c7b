# shadercheck_add_tests(DIR [LABELS label...] [RENDERER spec] [TEST_PREFIX prefix]
#                       [TIMEOUT seconds] [EXTRA_ARGS arg...])
#
# Registers one CTest test per case file (*.yaml, *.yml) under DIR, found when
# ctest runs (as gtest_discover_tests finds tests): a case file added later is a
# test without re-running CMake. Each test is `shadercheck run FILE -j 1` (ctest -j
# runs them in parallel), named PREFIX + the file's path below DIR without its
# extension, folders joined by '.': cases/materials/materials-gold.yaml under
# `cases` is "materials.materials-gold", so `ctest -R materials-gold` runs it.
#   LABELS      ctest labels of every test (ctest -L)
#   RENDERER    --renderer of each run (auto, osmesa, egl, egl:device N)
#   TIMEOUT     ctest TIMEOUT of each test (default 60 s); shadercheck's own
#               --timeout per case stays as the case file or EXTRA_ARGS says
#   EXTRA_ARGS  more `shadercheck run` arguments (--fragment student.frag, ...)
# A case the renderer cannot draw (verdict `unsupported`) is reported as skipped.
set(_shadercheck_discover_script "${CMAKE_CURRENT_LIST_DIR}/shadercheckDiscoverTests.cmake")

function(shadercheck_add_tests dir)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "RENDERER;TEST_PREFIX;TIMEOUT" "LABELS;EXTRA_ARGS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "shadercheck_add_tests: unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  get_filename_component(dir "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT IS_DIRECTORY "${dir}")
    message(FATAL_ERROR "shadercheck_add_tests: ${dir} is not a folder")
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 60)
  endif()
  set(run_args -j 1)
  if(arg_RENDERER)
    list(APPEND run_args --renderer "${arg_RENDERER}")
  endif()
  list(APPEND run_args ${arg_EXTRA_ARGS})

  get_property(count GLOBAL PROPERTY _shadercheck_add_tests_count)
  if(NOT count)
    set(count 0)
  endif()
  math(EXPR count "${count} + 1")
  set_property(GLOBAL PROPERTY _shadercheck_add_tests_count ${count})
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/shadercheck_tests_${count}.cmake")
  # The executable's path is a generator expression: file(GENERATE) resolves it.
  # Bracket arguments keep the lists' semicolons as they are.
  set(labels "${arg_LABELS}")
  file(GENERATE OUTPUT "${include_file}" CONTENT
"set(SHADERCHECK_EXECUTABLE [==[$<TARGET_FILE:shadercheck::shadercheck>]==])
set(SHADERCHECK_DIR [==[${dir}]==])
set(SHADERCHECK_PREFIX [==[${arg_TEST_PREFIX}]==])
set(SHADERCHECK_LABELS [==[${labels}]==])
set(SHADERCHECK_TIMEOUT [==[${arg_TIMEOUT}]==])
set(SHADERCHECK_RUN_ARGS [==[${run_args}]==])
include([==[${_shadercheck_discover_script}]==])
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()
