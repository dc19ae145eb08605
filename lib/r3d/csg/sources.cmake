# The csg module: the CSG tree and its exact evaluation. CGAL is included only by the
# files under cgal/ (corefinement and the Nef fallback, hull, Minkowski, 2D triangulation,
# exact sections; each costs 15-60 s and about 2 GB of compiler memory).
find_package(CGAL CONFIG REQUIRED)
# Clipper (Debian's libpolyclipping) for the 2D booleans and offsets.
find_package(PkgConfig REQUIRED)
pkg_check_modules(R3D_POLYCLIPPING REQUIRED IMPORTED_TARGET GLOBAL polyclipping)
target_sources(render3d PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/csg_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/clipper_paths.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluate_2d.cpp
  ${CMAKE_CURRENT_LIST_DIR}/extrude.cpp
  ${CMAKE_CURRENT_LIST_DIR}/offset_2d.cpp
  ${CMAKE_CURRENT_LIST_DIR}/projection.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solids.cpp
  ${CMAKE_CURRENT_LIST_DIR}/minkowski_2d.cpp
)
target_link_libraries(render3d PRIVATE PkgConfig::R3D_POLYCLIPPING)
# The CGAL files build as an object library of their own, so that CGAL's usage requirements
# (-frounding-math above all, which stops the vectorizer) apply to them and to nothing else.
add_library(render3d_cgal OBJECT
  ${CMAKE_CURRENT_LIST_DIR}/cgal/exact_mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cgal/nef_boolean.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cgal/coplanar_faces.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cgal/rounded_repair.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cgal/touching_shells.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cgal/exact_cut.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cgal/triangulate_2d.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cgal/convex_hull.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cgal/minkowski.cpp
)
target_include_directories(render3d_cgal PRIVATE ${PROJECT_SOURCE_DIR}/lib)
target_compile_features(render3d_cgal PRIVATE cxx_std_20)
target_compile_options(render3d_cgal PRIVATE -Wall -Wextra)
target_link_libraries(render3d_cgal PRIVATE CGAL::CGAL glm::glm)
# They instantiate the same kernel and Nef templates, so compiled as one file they cost 134 s
# of CPU instead of 293 s (GCC -O3; 3.7 GB of memory). Editing one of them, a build without
# it recompiles only that file.
option(R3D_UNITY_CGAL "Compile the CGAL files as one translation unit" ON)
if(R3D_UNITY_CGAL)
  set_target_properties(render3d_cgal PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
endif()
target_sources(render3d PRIVATE $<TARGET_OBJECTS:render3d_cgal>)
target_link_libraries(render3d PRIVATE $<LINK_ONLY:CGAL::CGAL>)
