cmake_minimum_required(VERSION 3.25)
project(render3d VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(R3D_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(R3D_BUILD_TESTS "Build the tests" ${R3D_TOP_LEVEL})
option(R3D_BUILD_APPS "Build the render3d command-line tool" ON)
option(R3D_BUILD_BENCHMARKS "Build the benchmarks in reference/perf" ${R3D_TOP_LEVEL})
option(R3D_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(R3D_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; everything instrumented)" OFF)
# The Python module: built by a top-level build when pybind11 and Python's headers are there
# (the python test imports it from the build folder), so that the library is compiled once
# for the CLI, the tests and the module; pip install ./bindings/python sets it too.
set(_r3d_python_default OFF)
if(R3D_TOP_LEVEL AND NOT R3D_SANITIZE AND NOT R3D_FUZZ)
  find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(_r3d_python_default ON)
  endif()
endif()
option(R3D_BUILD_PYTHON "Build the Python module" ${_r3d_python_default})

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # The unit tests use a precompiled header (tests/CMakeLists.txt), which ccache caches only
  # with these sloppiness settings (its manual, "Precompiled headers").
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(R3D_SANITIZE)
  # -fno-sanitize-address-use-after-scope: an exception thrown from deep recursion on the
  # language's big evaluation stack (lang/interpreter.cpp) makes ASan skip unpoisoning that
  # stack ("ignoring __asan_handle_no_return"), which then reports false use-after-scope.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -fno-sanitize-address-use-after-scope)
  add_link_options(-fsanitize=address,undefined)
endif()

if(R3D_SANITIZE OR R3D_FUZZ)
  # Bounds checks in the standard library's containers (vector[], string[], front(), ...): ASan
  # sees an index past size() only when it also leaves the allocation, not within capacity.
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
endif()

if(R3D_FUZZ)
  # Coverage for libFuzzer and ASan+UBSan in every file; only tests/fuzz links libFuzzer itself.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -fno-sanitize-address-use-after-scope)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(Threads REQUIRED)

# Plugins (lib/r3d/core/plugin.h): modules opened with dlopen on first use, so that a run
# loads their libraries only when it needs them; in the build tree all in one folder.
include(GNUInstallDirs)
set(R3D_PLUGIN_BUILD_DIR ${PROJECT_BINARY_DIR}/plugins)
set(R3D_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/render3d)
# r3d_add_plugin(NAME USER SOURCE...): the plugin NAME, built into that folder with only its
# entry points visible and installed beside the library; USER (the target that opens it)
# depends on it, so that building USER builds it.
function(r3d_add_plugin name user)
  add_library(${name} MODULE ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${R3D_PLUGIN_BUILD_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  add_dependencies(${user} ${name})
  install(TARGETS ${name} LIBRARY DESTINATION ${R3D_PLUGIN_INSTALL_DIR})
endfunction()

add_subdirectory(lib)
if(R3D_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()
if(R3D_BUILD_APPS)
  find_package(CLI11 CONFIG REQUIRED)
  add_subdirectory(apps/render3d)
endif()
if(R3D_BUILD_APPS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  # The example gallery in docs/, rendered with the render3d just built.
  add_custom_target(gallery
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/docs/gallery.py --render3d $<TARGET_FILE:render3d_cli>
    DEPENDS render3d_cli
    COMMENT "Rendering the gallery into docs/images"
    VERBATIM)
  # The three-view drawings of docs/drawings.md.
  add_custom_target(drawings
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/docs/drawings.py --render3d $<TARGET_FILE:render3d_cli>
    DEPENDS render3d_cli
    COMMENT "Drawing docs/drawings.md's views into docs/images"
    VERBATIM)
  # docs/batch.md's pictures: thumbnails of the OpenSCAD examples and an animation, by batches.
  add_custom_target(batch_pictures
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/docs/batch.py --render3d $<TARGET_FILE:render3d_cli>
    DEPENDS render3d_cli
    COMMENT "Rendering docs/batch.md's pictures into docs/images"
    VERBATIM)
endif()
if(R3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(reference)
endif()
if(R3D_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(R3D_BUILD_BENCHMARKS)
  add_subdirectory(reference/perf)
endif()
