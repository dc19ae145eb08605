# Cross-checks against established tools, run live: POV-Ray and OpenSCAD 2021.01. Without one,
# its tests skip unless R3D_REQUIRE_REFERENCE is ON (tests/reference_tools.cmake).
include(${PROJECT_SOURCE_DIR}/tests/reference_tools.cmake)
r3d_find_reference_tool(POVRAY_EXECUTABLE povray)
r3d_find_reference_tool(OPENSCAD_EXECUTABLE openscad)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(R3D_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "the shared test data folder")

file(READ ${CMAKE_CURRENT_SOURCE_DIR}/scenes/scenes.json _scenes_json)
string(JSON _count LENGTH "${_scenes_json}" scenes)
math(EXPR _last "${_count} - 1")
foreach(i RANGE ${_last})
  string(JSON _name GET "${_scenes_json}" scenes ${i} name)
  r3d_add_tool_test(NAME pov.${_name} TOOL POVRAY_EXECUTABLE PROGRAM povray
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_pov_diff.py
      --render3d $<TARGET_FILE:render3d_cli> --povray ${POVRAY_EXECUTABLE}
      --scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes/scenes.json --data ${R3D_SHARED_DATA}
      --out ${CMAKE_CURRENT_BINARY_DIR}/pov ${_name})
  set_tests_properties(pov.${_name} PROPERTIES LABELS reference)
  # Where both renderers apply, the ray tracer against the rasterizer, same thresholds.
  string(JSON _versus ERROR_VARIABLE _no_versus GET "${_scenes_json}" scenes ${i} versus_raster)
  if(_versus STREQUAL "ON" AND TARGET render3d_embree)
    add_test(NAME raytrace.${_name}
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_pov_diff.py --versus-raster
        --render3d $<TARGET_FILE:render3d_cli>
        --scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes/scenes.json --data ${R3D_SHARED_DATA}
        --out ${CMAKE_CURRENT_BINARY_DIR}/pov ${_name})
    set_tests_properties(raytrace.${_name} PROPERTIES LABELS "reference;raytrace")
    # And the ray tracer against POV-Ray itself, with the same thresholds.
    r3d_add_tool_test(NAME pov_rt.${_name} TOOL POVRAY_EXECUTABLE PROGRAM povray
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_pov_diff.py --raytrace
        --render3d $<TARGET_FILE:render3d_cli> --povray ${POVRAY_EXECUTABLE}
        --scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes/scenes.json --data ${R3D_SHARED_DATA}
        --out ${CMAKE_CURRENT_BINARY_DIR}/pov ${_name})
    set_tests_properties(pov_rt.${_name} PROPERTIES LABELS "reference;raytrace")
  endif()
endforeach()


# docs/pipeline.md's three texture pictures: POV-Ray's textured_spot and render3d's with the
# bilinear and the default anisotropic filter, taken from the two live comparisons.
if(POVRAY_EXECUTABLE)
  set(_pov_diff ${CMAKE_CURRENT_SOURCE_DIR}/run_pov_diff.py --render3d $<TARGET_FILE:render3d_cli>
    --povray ${POVRAY_EXECUTABLE} --scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes/scenes.json --data ${R3D_SHARED_DATA}
    --out ${CMAKE_CURRENT_BINARY_DIR}/pictures)
  set(_pictures ${CMAKE_CURRENT_BINARY_DIR}/pictures)
  add_custom_target(texture_pictures
    COMMAND Python3::Interpreter ${_pov_diff} textured_spot
    COMMAND Python3::Interpreter ${_pov_diff} textured_spot_anisotropic
    COMMAND ${CMAKE_COMMAND} -E copy ${_pictures}/textured_spot/expected.png ${PROJECT_SOURCE_DIR}/docs/images/texture_pov.png
    COMMAND ${CMAKE_COMMAND} -E copy ${_pictures}/textured_spot/actual.png ${PROJECT_SOURCE_DIR}/docs/images/texture_bilinear.png
    COMMAND ${CMAKE_COMMAND} -E copy ${_pictures}/textured_spot_anisotropic/actual.png
      ${PROJECT_SOURCE_DIR}/docs/images/texture_anisotropic.png
    DEPENDS render3d_cli
    COMMENT "Rendering docs/pipeline.md's texture pictures (POV-Ray and render3d) into docs/images"
    VERBATIM)
endif()

# Geometry against OpenSCAD 2021.01 itself: volume, area and bounding box of exported STL.
file(GLOB _scad_models ${CMAKE_CURRENT_SOURCE_DIR}/openscad/models/*.scad)
r3d_add_tool_test(NAME openscad.geometry TOOL OPENSCAD_EXECUTABLE PROGRAM openscad
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/openscad/compare.py
    --render3d $<TARGET_FILE:render3d_cli> --openscad ${OPENSCAD_EXECUTABLE} ${_scad_models})
set_tests_properties(openscad.geometry PROPERTIES LABELS reference)

# Models in BOSL2's style (reference/openscad/bosl2_models) and BOSL2's own examples, with
# BOSL2 found on OPENSCADPATH as users install it (docs/openscad-compat.md).
file(GLOB _bosl2_models ${CMAKE_CURRENT_SOURCE_DIR}/openscad/bosl2_models/*.scad)
r3d_add_tool_test(NAME openscad.bosl2_models TOOL OPENSCAD_EXECUTABLE PROGRAM openscad
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/openscad/compare.py
    --render3d $<TARGET_FILE:render3d_cli> --openscad ${OPENSCAD_EXECUTABLE} ${_bosl2_models})
set_tests_properties(openscad.bosl2_models PROPERTIES LABELS reference TIMEOUT 900
  ENVIRONMENT OPENSCADPATH=${R3D_SHARED_DATA})

# OpenSCAD's own 50 examples, live (reference/openscad/examples.py); the target writes the
# results table and the pictures into docs/.
set(R3D_OPENSCAD_EXAMPLES ${R3D_SHARED_DATA}/openscad-examples)
r3d_add_tool_test(NAME openscad.examples TOOL OPENSCAD_EXECUTABLE PROGRAM openscad
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/openscad/examples.py
    --render3d $<TARGET_FILE:render3d_cli> --openscad ${OPENSCAD_EXECUTABLE} --examples ${R3D_OPENSCAD_EXAMPLES}
    --jobs 2 --images ${CMAKE_CURRENT_BINARY_DIR}/examples)
set_tests_properties(openscad.examples PROPERTIES LABELS reference PROCESSORS 2 TIMEOUT 1500)
if(OPENSCAD_EXECUTABLE)
  add_custom_target(openscad-examples
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/openscad/examples.py
      --render3d $<TARGET_FILE:render3d_cli> --openscad ${OPENSCAD_EXECUTABLE} --examples ${R3D_OPENSCAD_EXAMPLES}
      --jobs 2 --images ${PROJECT_SOURCE_DIR}/docs/images/openscad-examples
      --markdown ${PROJECT_SOURCE_DIR}/docs/openscad-examples.md || true
    DEPENDS render3d_cli
    COMMENT "Checking OpenSCAD's examples against openscad; writing docs/openscad-examples.md")
else()
  add_custom_target(openscad-examples
    COMMAND ${CMAKE_COMMAND} -E echo "openscad not found (OPENSCAD_EXECUTABLE): cannot check the examples"
    COMMAND ${CMAKE_COMMAND} -E false)
endif()
