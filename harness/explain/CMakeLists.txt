# sc_explain: naming what a failing render gets wrong: edits of the student's own
# shader that make it pass (repairs.h), else the reference shaders rendered with one
# candidate mistake each (mutant_match.h); explain.h is the one entry point. Used by `run --explain` and
# by `grade` in its workers.
add_library(sc_explain STATIC
  cause_names.cpp
  chapter_names.cpp
  explain.cpp
  explain_hook.cpp
  mutant_match.cpp
  quoted_range.cpp
  repairs.cpp
  repairs_local.cpp
  repair_order.cpp
  other_views.cpp
  shader_view.cpp
  term_of_name.cpp)
target_include_directories(sc_explain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sc_explain PUBLIC sc_run sc_accuracy)
target_link_libraries(shadercheck-engine PRIVATE sc_explain)
