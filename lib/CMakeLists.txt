# The render3d library, module by module in the stages' order (docs/pipeline.md: each module
# after the modules it includes; tests/lint/include_order.py checks the order). Modules with
# many files list their own sources (and private dependencies) in their sources.cmake.
set(R3D_MODULES core math image geometry raster scene modeling io shading raytrace csg text render drawing export lang load)
set(R3D_core_SOURCES r3d/core/error.cpp r3d/core/diagnostics.cpp r3d/core/progress.cpp r3d/core/thread_pool.cpp
  r3d/core/plugin.cpp r3d/core/code_location.cpp r3d/core/cancel.cpp r3d/core/huge_pages.cpp)
set(R3D_math_SOURCES r3d/math/degree_trig.cpp)
set(R3D_image_SOURCES r3d/image/image.cpp r3d/image/color.cpp r3d/image/compare.cpp)
set(R3D_geometry_SOURCES r3d/geometry/mesh.cpp r3d/geometry/normals.cpp r3d/geometry/edges.cpp)
set(R3D_raster_SOURCES r3d/raster/clip.cpp r3d/raster/rasterizer.cpp r3d/raster/lines.cpp)
set(R3D_scene_SOURCES r3d/scene/camera.cpp r3d/scene/material.cpp r3d/scene/scene.cpp)
set(R3D_io_SOURCES r3d/io/atomic_file.cpp r3d/io/image_io.cpp r3d/io/png_io.cpp r3d/io/png_deflate.cpp r3d/io/image_plugin.cpp
  r3d/io/mesh_io.cpp r3d/io/mapped_file.cpp r3d/io/stl_io.cpp r3d/io/dxf_io.cpp r3d/io/obj_io.cpp r3d/io/off_io.cpp r3d/io/ply_io.cpp r3d/io/molecule_io.cpp
  r3d/io/dem_io.cpp r3d/io/npz_io.cpp r3d/io/animation_io.cpp r3d/io/texture_file.cpp)
set(R3D_shading_SOURCES r3d/shading/lighting.cpp r3d/shading/lighting_batch.cpp r3d/shading/shadow_map.cpp
  r3d/shading/texture_mapping.cpp)
set(R3D_raytrace_SOURCES r3d/raytrace/ray_tracer.cpp r3d/raytrace/embree_api.cpp)
set(R3D_render_SOURCES r3d/render/view.cpp r3d/render/renderer.cpp r3d/render/shade_pass.cpp r3d/render/stereo.cpp
  r3d/render/axes.cpp r3d/render/ray_pass.cpp)
set(R3D_drawing_SOURCES r3d/drawing/hidden_lines.cpp r3d/drawing/multiview.cpp r3d/drawing/drawing_writer.cpp)
set(R3D_export_SOURCES r3d/export/pov_writer.cpp r3d/export/shape_writer.cpp)
set(R3D_load_SOURCES r3d/load/scene_file.cpp r3d/load/editable_scene.cpp)
add_library(render3d)
foreach(module IN LISTS R3D_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/r3d/${module}/sources.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/r3d/${module}/sources.cmake)
  else()
    target_sources(render3d PRIVATE ${R3D_${module}_SOURCES})
  endif()
endforeach()
add_library(render3d::render3d ALIAS render3d)
target_include_directories(render3d PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_compile_features(render3d PUBLIC cxx_std_20)
# Same floating point on every build: no fused multiply-add contraction.
# -Wno-restrict: GCC 12 false positives on std::string concatenation at -O3.
# -fno-math-errno lets sqrt vectorize (results are unchanged: errno is never read).
target_compile_options(render3d PRIVATE -Wall -Wextra -Wno-restrict -ffp-contract=off -fno-math-errno)
# nlohmann-json (header-only) writes JSON diagnostics; consumers of the package never need it.
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(render3d PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# glm is in public headers; the rest stays private.
target_link_libraries(render3d PUBLIC glm::glm Threads::Threads
  PRIVATE OpenMeshCore fmt::fmt)
# PNG through libpng, in the library (io/png_io.cpp).
find_package(PNG REQUIRED)
target_link_libraries(render3d PRIVATE PNG::PNG)
# dxflib reads DXF drawings for import() (io/dxf_io.cpp).
find_package(PkgConfig REQUIRED)
# (By full path rather than an imported target: consumers of the static library link it as is.)
pkg_check_modules(DXFLIB REQUIRED dxflib)
target_include_directories(render3d PRIVATE ${DXFLIB_INCLUDE_DIRS})
target_link_libraries(render3d PRIVATE ${DXFLIB_LINK_LIBRARIES})
# zlib inflates the members of NumPy .npz archives (io/npz_io.cpp) and deflates PNG image data
# in parallel row groups (io/png_deflate.cpp); by full path, as dxflib.
find_package(ZLIB REQUIRED)
target_include_directories(render3d PRIVATE ${ZLIB_INCLUDE_DIRS})
target_link_libraries(render3d PRIVATE ${ZLIB_LIBRARIES})

include(GNUInstallDirs)
# Plugins (core/plugin.h, R3D_PLUGIN_*_DIR set at the top level): where plugin.cpp looks.
set_source_files_properties(r3d/core/plugin.cpp PROPERTIES COMPILE_DEFINITIONS
  "R3D_INSTALL_PLUGIN_DIR_RELATIVE=\"${R3D_PLUGIN_INSTALL_DIR}\";R3D_INSTALL_PLUGIN_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/render3d\";R3D_BUILD_PLUGIN_DIR=\"${R3D_PLUGIN_BUILD_DIR}\"")
target_link_libraries(render3d PRIVATE ${CMAKE_DL_LIBS})
# The image formats beyond PNG (JPEG, TIFF, EXR) through OpenImageIO (io/image_plugin.h): a
# run that writes PNG never loads OpenImageIO's ~250 libraries.
r3d_add_plugin(render3d_oiio render3d r3d/io/oiio_plugin.cpp r3d/io/oiio_texture.cpp)
target_include_directories(render3d_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(render3d_oiio PRIVATE OpenImageIO::OpenImageIO)
# The ray tracer's BVH and ray queries through Embree (raytrace/embree_api.h): Embree and TBB
# load only for --renderer raytrace. Without Embree the ray tracer says the plugin is missing.
find_package(embree 3 CONFIG)
if(embree_FOUND)
  r3d_add_plugin(render3d_embree render3d r3d/raytrace/embree_plugin.cpp)
  target_include_directories(render3d_embree PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(render3d_embree PRIVATE embree)
elseif(R3D_REQUIRE_REFERENCE)
  message(FATAL_ERROR "Embree 3 (libembree-dev) not found: the ray tracer's reference scenes need it")
endif()

# The installed package: the public headers and a shared library (cmake/package.cmake).
include(cmake/package.cmake)
