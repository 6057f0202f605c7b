# sc_grade: grading a class's submissions (docs/GRADING.md). Uses the run layer's
# worker pool and the renderer in workers only; yaml-cpp for the assignment file
# (assignment_loader.cpp alone); libzip (pkg-config) to read .zip submissions in memory; the
# lint layer for per-student findings.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

add_library(sc_grade STATIC
  assignment_loader.cpp
  zip_reader.cpp
  submission.cpp
  integrity.cpp
  grade_job.cpp
  scoring.cpp
  journal.cpp
  grade_plan.cpp
  platform.cpp
  grade_run.cpp
  limits_check.cpp
  grade_merge.cpp)
target_link_libraries(sc_grade
  PUBLIC sc_run sc_core sc_cases sc_gradebook sc_explain
  PRIVATE sc_render sc_image sc_binding sc_report sc_gradebook sc_lint yaml-cpp::yaml-cpp nlohmann_json::nlohmann_json
          PkgConfig::LIBZIP)

target_sources(shadercheck-engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/cmd_grade.cpp
                                          ${CMAKE_CURRENT_SOURCE_DIR}/../cli/cmd_merge.cpp)
target_link_libraries(shadercheck-engine PRIVATE sc_grade)
