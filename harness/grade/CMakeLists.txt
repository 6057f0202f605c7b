# sc_grade: grading a class's submissions (docs/GRADING.md). Uses the run layer's
# worker pool and the renderer in workers only; yaml-cpp for the assignment file
# (assignment_loader.cpp alone); zlib to read .zip submissions in memory; the
# lint layer for per-student findings when it is part of the build.
find_package(ZLIB REQUIRED)

add_library(sc_grade STATIC
  assignment_loader.cpp
  zip_reader.cpp
  submission.cpp
  integrity.cpp
  grade_job.cpp
  scoring.cpp
  journal.cpp
  outputs.cpp
  student_report.cpp
  progress.cpp
  grade_plan.cpp
  grade_run.cpp)
target_link_libraries(sc_grade
  PUBLIC sc_run sc_core sc_cases
  PRIVATE sc_render sc_image sc_binding sc_report yaml-cpp::yaml-cpp nlohmann_json::nlohmann_json ZLIB::ZLIB)
if(TARGET sc_lint)
  target_link_libraries(sc_grade PRIVATE sc_lint)
  target_compile_definitions(sc_grade PRIVATE SC_GRADE_HAVE_LINT)
endif()

target_sources(shadercheck-engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/cmd_grade.cpp)
target_link_libraries(shadercheck-engine PRIVATE sc_grade)
