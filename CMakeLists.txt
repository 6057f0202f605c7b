cmake_minimum_required(VERSION 3.25)
project(shadercheck VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Both executables side by side in build/: `shadercheck` finds `shadercheck-engine` beside itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Every dependency comes from a Debian 12 package (see docs/ and scripts/deps.txt).
find_package(Threads REQUIRED)          # glslang's CMake config needs it first
find_package(PkgConfig REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)  # target: yaml-cpp (no namespace in 0.7)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(SECCOMP REQUIRED IMPORTED_TARGET libseccomp)  # the worker sandbox (run/sandbox.cpp)
find_package(OpenImageIO 2.4 CONFIG REQUIRED)
# OpenImageIO 2.4's exported include dirs name opencv4's folder, which only exists
# with libopencv-core-dev installed; drop the folders that do not exist.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_inc_ok "")
foreach(_d IN LISTS _oiio_inc)
  if(EXISTS "${_d}")
    list(APPEND _oiio_inc_ok "${_d}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc_ok}")

option(SC_FUZZ "build the libFuzzer targets (needs clang; scripts/fuzz)" OFF)
if(SC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SC_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ (Debian: clang libclang-rt-dev)")
  endif()
  # Every library the targets link gets coverage and the sanitizers too.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(harness)
if(SC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# install(), the CMake package (find_package(shadercheck)) and the .deb (cpack).
include(cmake/install.cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
