# The modeling module: OpenSCAD-exact primitives (no third-party dependencies).
target_sources(render3d PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/primitives.cpp
)
