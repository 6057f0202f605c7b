# A project that uses shadercheck from an install prefix, as a course or a game
# would: find_package(shadercheck), then one CTest test per case file.
#   cmake -S tests/downstream -B build-downstream -DCMAKE_PREFIX_PATH=/usr/local
#   ctest --test-dir build-downstream -j4           # every case, in parallel
#   ctest --test-dir build-downstream -R materials-gold
cmake_minimum_required(VERSION 3.25)
project(shadercheck_downstream NONE)
enable_testing()

find_package(shadercheck 0.2 REQUIRED)

# The lab's cases as installed (share/shadercheck/cases), labelled "lab".
shadercheck_add_tests("${shadercheck_DATA_DIR}/cases" LABELS lab RENDERER auto)
# This project's own cases (their shaders and goldens beside them), labelled "own".
shadercheck_add_tests(cases LABELS own TEST_PREFIX own. TIMEOUT 120)
