# The installed package (docs/cpp.md): the public headers listed here and nothing else, and a
# shared librender3d.so made of the same objects as the static library that the CLI, the tests
# and the Python module link (a static program starts without relocating a shared library).
# Everything the library uses stays inside the shared library, so a consumer finds only what
# the public headers include: GLM.

# The API. A header here includes only headers here, the standard library and GLM
# (tests/consumer checks both from the install tree).
set(R3D_PUBLIC_HEADERS
  r3d/core/error.h r3d/core/diagnostics.h r3d/core/uninit_vector.h
  r3d/math/types.h
  r3d/geometry/mesh.h r3d/geometry/polygon2d.h
  r3d/image/image.h r3d/image/color.h r3d/image/compare.h
  r3d/scene/camera.h r3d/scene/light.h r3d/scene/material.h r3d/scene/scene.h r3d/scene/texture.h
  r3d/image/texture_sampler.h
  r3d/render/renderer.h r3d/render/view.h r3d/render/stereo.h
  r3d/csg/csg_tree.h r3d/csg/evaluate.h
  r3d/lang/interpreter.h r3d/lang/library_folder.h
  r3d/load/scene_file.h
  r3d/io/mesh_io.h r3d/io/image_io.h
  r3d/export/pov_writer.h r3d/export/shape_writer.h
  r3d/text/text_mesh.h
  r3d/drawing/hidden_lines.h r3d/drawing/multiview.h r3d/drawing/drawing_writer.h
)

add_library(render3d_shared SHARED)
target_sources(render3d_shared PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  FILES ${R3D_PUBLIC_HEADERS})
target_include_directories(render3d_shared INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(render3d_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,render3d>" PUBLIC glm::glm)
target_compile_features(render3d_shared PUBLIC cxx_std_20)
# Exported: the r3d namespace (and the plugin's C entry points); the instances of CGAL, fmt
# and the standard library's templates stay local, so they never meet a consumer's own.
set(_r3d_symbols ${CMAKE_CURRENT_SOURCE_DIR}/cmake/render3d.map)
target_link_options(render3d_shared PRIVATE "LINKER:--version-script=${_r3d_symbols}")
if(NOT R3D_SANITIZE AND NOT R3D_FUZZ)  # (a sanitized shared library leaves the runtime to the program)
  target_link_options(render3d_shared PRIVATE "LINKER:--no-undefined")
endif()
set_target_properties(render3d_shared PROPERTIES OUTPUT_NAME render3d EXPORT_NAME render3d
  LINKER_LANGUAGE CXX LINK_DEPENDS ${_r3d_symbols}
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# The public header list, for tests/consumer.
file(WRITE ${PROJECT_BINARY_DIR}/public_headers.txt "${R3D_PUBLIC_HEADERS}")

include(CMakePackageConfigHelpers)
install(TARGETS render3d_shared EXPORT render3dTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT render3dTargets NAMESPACE render3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/render3d)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/render3dConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/render3dConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/render3d)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/render3dConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/render3dConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/render3dConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/render3d)
