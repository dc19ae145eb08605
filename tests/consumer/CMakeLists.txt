# A program built against the installed render3d package, as a user would build one, and
# every installed header compiled alone (one translation unit each).
cmake_minimum_required(VERSION 3.25)
project(render3d_consumer LANGUAGES CXX)
find_package(render3d 0.1 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE render3d::render3d)
set_target_properties(consumer PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS consumer RUNTIME DESTINATION bin)

# The examples of docs/cpp.md, example_N.cpp (docs_examples.py copies them out of the page).
set(R3D_DOCS_EXAMPLES_DIR "" CACHE PATH "Folder of the C++ examples copied from docs/cpp.md")
file(GLOB _examples ${R3D_DOCS_EXAMPLES_DIR}/example_*.cpp)
foreach(example ${_examples})
  get_filename_component(name ${example} NAME_WE)
  add_executable(docs_${name} ${example})
  target_link_libraries(docs_${name} PRIVATE render3d::render3d)
endforeach()

# Each installed header alone: it must compile with nothing included before it.
get_target_property(_include_dirs render3d::render3d INTERFACE_INCLUDE_DIRECTORIES)
list(GET _include_dirs 0 _include_dir)
file(GLOB_RECURSE _headers RELATIVE ${_include_dir} ${_include_dir}/r3d/*)
set(_units)
foreach(header ${_headers})
  string(MAKE_C_IDENTIFIER ${header} name)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/alone/${name}.cpp)
  file(WRITE ${unit} "#include <${header}>\n")
  list(APPEND _units ${unit})
endforeach()
add_library(headers_alone OBJECT ${_units})
target_link_libraries(headers_alone PRIVATE render3d::render3d)
target_compile_options(headers_alone PRIVATE -Wall -Wextra -Werror)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/installed_headers.txt "${_headers}")
