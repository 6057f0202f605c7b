# Included by ctest (TEST_INCLUDE_FILES) for each shadercheck_add_tests() call, with
# SHADERCHECK_EXECUTABLE, _DIR, _PREFIX, _LABELS, _TIMEOUT and _RUN_ARGS set: adds a
# test per case file found now. Dot-folders are skipped, as `shadercheck run` skips them.
file(GLOB_RECURSE _sc_cases LIST_DIRECTORIES false RELATIVE "${SHADERCHECK_DIR}"
     "${SHADERCHECK_DIR}/*.yaml" "${SHADERCHECK_DIR}/*.yml")
list(SORT _sc_cases)
foreach(_sc_rel IN LISTS _sc_cases)
  if(_sc_rel MATCHES "(^|/)\\.")
    continue()
  endif()
  string(REGEX REPLACE "\\.ya?ml$" "" _sc_name "${_sc_rel}")
  string(REPLACE "/" "." _sc_name "${SHADERCHECK_PREFIX}${_sc_name}")
  add_test("${_sc_name}" "${SHADERCHECK_EXECUTABLE}" run "${SHADERCHECK_DIR}/${_sc_rel}" ${SHADERCHECK_RUN_ARGS})
  set_tests_properties("${_sc_name}" PROPERTIES
    LABELS "${SHADERCHECK_LABELS}"
    TIMEOUT "${SHADERCHECK_TIMEOUT}"
    SKIP_REGULAR_EXPRESSION "UNSUPPORTED: ")
endforeach()
