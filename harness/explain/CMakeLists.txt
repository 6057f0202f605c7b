# sc_explain: naming the term a failing render gets wrong, by rendering the
# reference shaders with one candidate mistake each (mutants of the stage the
# student wrote) and picking the closest (explain.h). Used by `run --explain` and
# by `grade` in its workers.
add_library(sc_explain STATIC
  cause_names.cpp
  explain.cpp
  explain_hook.cpp)
target_include_directories(sc_explain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sc_explain PUBLIC sc_run sc_accuracy)
target_link_libraries(shadercheck-engine PRIVATE sc_explain)
