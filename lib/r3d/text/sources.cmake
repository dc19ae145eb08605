# The text module: strings -> 2D outlines (OpenSCAD's text()). Fonts through fontconfig,
# shaping through HarfBuzz, outlines through FreeType; all private to the library.
find_package(PkgConfig REQUIRED)
# GLOBAL: the static library's consumers (apps, tests) link these too.
pkg_check_modules(R3D_FREETYPE REQUIRED IMPORTED_TARGET GLOBAL freetype2)
pkg_check_modules(R3D_HARFBUZZ REQUIRED IMPORTED_TARGET GLOBAL harfbuzz)
pkg_check_modules(R3D_FONTCONFIG REQUIRED IMPORTED_TARGET GLOBAL fontconfig)
target_sources(render3d PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/font_lookup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/text_shape.cpp
  ${CMAKE_CURRENT_LIST_DIR}/text_mesh.cpp
)
target_link_libraries(render3d PRIVATE PkgConfig::R3D_FREETYPE PkgConfig::R3D_HARFBUZZ PkgConfig::R3D_FONTCONFIG)
