# The csg module: the CSG tree and its exact evaluation. CGAL is included only by the two
# files under nef/ (each costs 45-60 s and about 2 GB of compiler memory).
find_package(CGAL CONFIG REQUIRED)
target_sources(render3d PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/csg_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluate.cpp
)
# The CGAL files build as an object library of their own, so that CGAL's usage requirements
# (-frounding-math above all, which stops the vectorizer) apply to them and to nothing else.
add_library(render3d_nef OBJECT
  ${CMAKE_CURRENT_LIST_DIR}/nef/exact_mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nef/nef_boolean.cpp
)
target_include_directories(render3d_nef PRIVATE ${PROJECT_SOURCE_DIR}/lib)
target_compile_features(render3d_nef PRIVATE cxx_std_20)
target_compile_options(render3d_nef PRIVATE -Wall -Wextra)
target_link_libraries(render3d_nef PRIVATE CGAL::CGAL glm::glm)
target_sources(render3d PRIVATE $<TARGET_OBJECTS:render3d_nef>)
target_link_libraries(render3d PRIVATE $<LINK_ONLY:CGAL::CGAL>)
