# Benchmarks, run by hand (see docs/performance.md); never timed in the tests.
add_executable(raster_bench raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE render3d::render3d)
include(${CMAKE_CURRENT_SOURCE_DIR}/llvmpipe.cmake)
add_executable(csg_bench csg_bench.cpp)
target_link_libraries(csg_bench PRIVATE render3d::render3d)
# The ray tracer's BVH build for 1M triangles (run_raytrace_bench.py runs it).
add_executable(bvh_bench bvh_bench.cpp)
target_link_libraries(bvh_bench PRIVATE render3d::render3d)
# The stages of rendering a mesh file, timed in one process (docs/performance.md, "Mesh files").
add_executable(mesh_stage_bench mesh_stage_bench.cpp)
target_link_libraries(mesh_stage_bench PRIVATE render3d::render3d)
# The PNG writer's filters and zlib levels on existing PNGs (docs/performance.md, "PNG writing").
add_executable(png_write_bench png_write_bench.cpp)
target_link_libraries(png_write_bench PRIVATE render3d::render3d)
