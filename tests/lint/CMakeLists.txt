# Tests of the lint half (sc_lint and `shadercheck lint`).
#   sc_lint_tests  GoogleTest: the front end, every rule's inline expectations, the driver, the formats
#   lint_cli_*     the shadercheck binary: exit statuses, reference shaders, README table
include(GoogleTest)

# The repository root (this file is tests/lint/ in it).
get_filename_component(SC_LINT_REPO "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

add_executable(sc_lint_tests
  frontend_test.cpp
  frontend_constructs_test.cpp
  program_test.cpp
  rule_expectations_test.cpp
  driver_test.cpp
  formats_test.cpp)
target_link_libraries(sc_lint_tests PRIVATE sc_lint sc_report nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sc_lint_tests PRIVATE LINT_TEST_SHADERS="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
gtest_discover_tests(sc_lint_tests TEST_PREFIX "lint." DISCOVERY_TIMEOUT 60)

add_test(NAME lint_cli_exit_status
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:shadercheck> ${CMAKE_CURRENT_SOURCE_DIR}/shaders)

# The shipped reference shaders lint clean: no error, warning or note.
add_test(NAME lint_cli_reference_shaders_clean
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/reference_shaders_test.sh $<TARGET_FILE:shadercheck> ${SC_LINT_REPO}/shaders)
set_tests_properties(lint_cli_reference_shaders_clean PROPERTIES SKIP_RETURN_CODE 77)

# README's rules table is what `shadercheck lint --list-rules --format markdown` prints.
add_test(NAME lint_cli_readme_rules_table
         COMMAND sh ${SC_LINT_REPO}/scripts/gen_doc_tables.sh --check $<TARGET_FILE:shadercheck> ${SC_LINT_REPO}/README.md)
set_tests_properties(lint_cli_readme_rules_table PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME lint_cli_docs_rules_table
         COMMAND sh ${SC_LINT_REPO}/scripts/gen_doc_tables.sh --check $<TARGET_FILE:shadercheck> ${SC_LINT_REPO}/docs/LINT.md)

# docs/LINT.md's precision figures are what the committed verdicts give (validation 2).
add_test(NAME lint_precision_figures
         COMMAND python3 ${SC_LINT_REPO}/scripts/lint_precision.py score ${SC_LINT_REPO}/tests/lint/precision/lighting-3.tsv
                 --split "unnormalized-direction:interpolated input")
set_tests_properties(lint_precision_figures PROPERTIES PASS_REGULAR_EXPRESSION
                     "pow-unclamped-base \\| 2 \\| 0 \\| 0 \\| 100 %.*unnormalized-direction \\(interpolated input\\) \\| 8 \\| 1 \\| 0 \\| 89 %")

# The shipped cases bind every uniform their shaders use, with values that fit (--cases).
add_test(NAME lint_cli_shipped_cases_bindings
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/reference_shaders_test.sh $<TARGET_FILE:shadercheck> ${SC_LINT_REPO}/cases --cases)
set_tests_properties(lint_cli_shipped_cases_bindings PROPERTIES SKIP_RETURN_CODE 77)

# Lint-on-save must not pay for image or GL libraries (OpenImageIO alone costs ~170 ms per process).
add_test(NAME lint_cli_links_no_image_or_gl_library
         COMMAND sh -c "if ldd \"$1\" | grep -i -E 'OpenImageIO|OSMesa|libGL|libEGL|libOpenEXR'; then echo 'shadercheck links an image or GL library'; exit 1; fi; echo ok"
                 sh $<TARGET_FILE:shadercheck>)


# The corpus script (scripts/lint_corpus.py) on our own shaders and on tests/lint/corpus (our
# minimal reproductions of the public-corpus study, issue 19), with glslangValidator as the
# reference: no crash, no parse failure, no error on anything glslangValidator accepts.
add_test(NAME lint_corpus_own_shaders
         COMMAND python3 ${SC_LINT_REPO}/scripts/lint_corpus.py --check -j 2 --shadercheck $<TARGET_FILE:shadercheck>
                 ${SC_LINT_REPO}/shaders ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(lint_corpus_own_shaders PROPERTIES SKIP_RETURN_CODE 77)
