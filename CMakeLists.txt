cmake_minimum_required(VERSION 3.25)
project(shadercheck VERSION 0.1.0 LANGUAGES CXX)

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
# GL: headers only. The renderer loads libOSMesa.so.8 / libEGL.so.1 with dlopen and
# every GL entry point through the context's GetProcAddress (harness/render/gl_context.h),
# so no executable links a GL library and one binary runs where only one of them exists
# (Debian sid has no OSMesa). A backend is compiled when its headers are found;
# SHADERCHECK_OSMESA=OFF / SHADERCHECK_EGL=OFF leave one out (to try an EGL-only build).
option(SHADERCHECK_OSMESA "Build the OSMesa backend if libosmesa6-dev is installed" ON)
option(SHADERCHECK_EGL "Build the EGL backend if libegl-dev is installed" ON)
pkg_check_modules(GL_HEADERS QUIET gl)    # GL/glcorearb.h: libgl-dev
find_path(SC_GLCOREARB_DIR GL/glcorearb.h HINTS ${GL_HEADERS_INCLUDE_DIRS})
if(NOT SC_GLCOREARB_DIR)
  message(FATAL_ERROR "GL/glcorearb.h not found: install libgl-dev (and mesa-common-dev)")
endif()
if(SHADERCHECK_OSMESA)
  pkg_check_modules(OSMESA QUIET osmesa)  # GL/osmesa.h: libosmesa6-dev (Mesa < 25.1 only)
endif()
if(SHADERCHECK_EGL)
  pkg_check_modules(EGL QUIET egl)        # EGL/egl.h, EGL/eglext.h: libegl-dev
endif()
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
  message(FATAL_ERROR "No GL context backend: install libegl-dev (and libegl1 libegl-mesa0 to run), "
                      "or libosmesa6-dev where Debian still has it (Debian 12, 13)")
endif()
set(_sc_backends "")
foreach(_b OSMESA EGL)
  if(${_b}_FOUND)
    list(APPEND _sc_backends ${_b})
  endif()
endforeach()
message(STATUS "GL context backends: ${_sc_backends} (their libraries are loaded at run time)")
# Include paths and flags of the pkg-config modules, never their -lGL/-lEGL/-lOSMesa.
function(sc_header_target name prefix)
  add_library(${name} INTERFACE)
  target_include_directories(${name} INTERFACE ${${prefix}_INCLUDE_DIRS})
  target_compile_options(${name} INTERFACE ${${prefix}_CFLAGS_OTHER})
endfunction()
sc_header_target(sc_gl_headers GL_HEADERS)
target_include_directories(sc_gl_headers INTERFACE ${SC_GLCOREARB_DIR})
if(OSMESA_FOUND)
  sc_header_target(sc_osmesa_headers OSMESA)
endif()
if(EGL_FOUND)
  sc_header_target(sc_egl_headers EGL)
endif()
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

add_subdirectory(harness)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
