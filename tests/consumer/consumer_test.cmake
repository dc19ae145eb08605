# Installs the build into a private prefix, then configures, builds and runs the consumer
# against it, with every private dependency of the library made unfindable. Checks that the
# install holds exactly the public headers, and that they include nothing but themselves, the
# standard library and GLM. Run with -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
get_filename_component(DOCS_DIR ${SOURCE_DIR}/../../docs ABSOLUTE)
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# The private dependencies: a find_package of any of them in the package config fails.
set(private CGAL OpenMesh OpenImageIO fmt PNG ZLIB Freetype harfbuzz Fontconfig PkgConfig
  nlohmann_json CLI11 Threads)
set(disable)
foreach(p ${private})
  list(APPEND disable -DCMAKE_DISABLE_FIND_PACKAGE_${p}=ON)
endforeach()
# docs/cpp.md's examples, each ```cpp block of the page as it is there.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
run(${Python3_EXECUTABLE} ${SOURCE_DIR}/docs_examples.py ${DOCS_DIR}/cpp.md ${WORK_DIR}/docs_examples 2)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G Ninja -DCMAKE_PREFIX_PATH=${prefix} ${disable}
  -DR3D_DOCS_EXAMPLES_DIR=${WORK_DIR}/docs_examples)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)

# Exactly the public headers are installed.
file(READ ${BUILD_DIR}/public_headers.txt public)
file(READ ${WORK_DIR}/build/installed_headers.txt installed)
list(SORT public)
list(SORT installed)
if(NOT public STREQUAL installed)
  message(FATAL_ERROR "installed headers differ from the public list\npublic:    ${public}\ninstalled: ${installed}")
endif()
list(LENGTH installed count)
message(STATUS "${count} public headers installed")

# What the headers include, from the compiler's own dependency lists: the install, GLM, the
# C++ and C libraries; a header of a private dependency (CGAL, OpenMesh, fmt, ...) fails.
run(ninja -C ${WORK_DIR}/build -t deps)
string(REPLACE "\n" ";" lines "${out}")
foreach(line ${lines})
  string(STRIP "${line}" dep)
  if(NOT dep MATCHES "^/" OR dep MATCHES "/alone/|/docs_examples/|/main.cpp$")
    continue()
  endif()
  if(dep MATCHES "^${prefix}/include/r3d/" OR dep MATCHES "/include/glm/"
     OR dep MATCHES "^/usr/include/c\\+\\+/" OR dep MATCHES "^/usr/lib/gcc/"
     OR dep MATCHES "^/usr/include/x86_64-linux-gnu/" OR dep MATCHES "^/usr/include/[a-z_0-9-]+\\.h$"
     OR dep MATCHES "^/usr/include/(sys|bits|linux|asm|asm-generic|gnu)/")
    continue()
  endif()
  message(FATAL_ERROR "an installed header includes a private dependency's header: ${dep}")
endforeach()

run(${WORK_DIR}/build/consumer)
# Installed beside the library, the program finds the installed standard library.
run(${CMAKE_COMMAND} --install ${WORK_DIR}/build --prefix ${prefix})
run(${prefix}/bin/consumer ${prefix})
message(STATUS "${out}")
# docs/cpp.md's first example renders the gallery's picture of its scene, byte for byte.
set(scene ${DOCS_DIR}/examples/cpp_example.scad)
run(${WORK_DIR}/build/docs_example_1 ${scene} ${WORK_DIR}/example.png)
run(${prefix}/bin/render3d ${scene} -o ${WORK_DIR}/cli.png --imgsize 480,360 --aa 3)
run(${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/example.png ${WORK_DIR}/cli.png)
run(${WORK_DIR}/build/docs_example_2)
message(STATUS "docs example 2: ${out}")
# So does the installed CLI.
file(WRITE ${WORK_DIR}/cli_scene.scad "use <render3d/house.scad>\nhouse();\n")
run(${CMAKE_COMMAND} -E env --unset=OPENSCADPATH ${prefix}/bin/render3d export ${WORK_DIR}/cli_scene.scad -o ${WORK_DIR}/house.stl)
