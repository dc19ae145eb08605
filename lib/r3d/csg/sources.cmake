# The csg module: the CSG tree and its exact evaluation. CGAL is included only by the two
# files under nef/ (each costs 45-60 s and about 2 GB of compiler memory).
find_package(CGAL CONFIG REQUIRED)
target_sources(render3d PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/csg_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nef/exact_mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nef/nef_boolean.cpp
)
target_link_libraries(render3d PRIVATE CGAL::CGAL)
