# Unit tests: one Catch2 executable, each TEST_CASE registered as a ctest test.
find_package(Catch2 REQUIRED)
include(Catch)

# The shared test data (meshes) lives next to the repository.
set(R3D_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder holding the shared test data (meshes/...)")

add_executable(r3d_unit_tests
  unit/main.cpp
  unit/core/saturate_test.cpp
  unit/core/diagnostics_test.cpp
  unit/core/thread_pool_test.cpp
  unit/core/cancel_test.cpp
  unit/csg/csg_test.cpp
  unit/csg/clean_mesh_test.cpp
  unit/csg/box_pairs_test.cpp
  unit/csg/solids_test.cpp
  unit/csg/twod_test.cpp
  unit/drawing/multiview_test.cpp
  unit/fuzz/fuzz_regressions_test.cpp
  fuzz/fuzz_bodies.cpp
  fuzz/fuzz_csg_body.cpp
  unit/geometry/mesh_test.cpp
  unit/geometry/normals_test.cpp
  unit/geometry/edges_test.cpp
  unit/image/color_test.cpp
  unit/image/compare_test.cpp
  unit/image/image_test.cpp
  unit/io/image_io_test.cpp
  unit/io/png_write_test.cpp
  unit/io/mesh_io_test.cpp
  unit/io/ply_io_test.cpp
  unit/io/obj_io_test.cpp
  unit/io/obj_chunks_test.cpp
  unit/io/number_text_test.cpp
  unit/io/stl_io_test.cpp
  unit/io/off_io_test.cpp
  unit/geometry/fan_normals_test.cpp
  unit/io/molecule_io_test.cpp
  unit/io/dem_io_test.cpp
  unit/lang/eval_test.cpp
  unit/lang/geometry_test.cpp
  unit/lang/golden_test.cpp
  unit/lang/lexer_test.cpp
  unit/lang/parser_test.cpp
  unit/lang/text_test.cpp
  unit/lang/solids_test.cpp
  unit/lang/molecule_test.cpp
  unit/lang/terrain_test.cpp
  unit/lang/value_test.cpp
  unit/load/editable_scene_test.cpp
  unit/modeling/primitives_test.cpp
  unit/modeling/bezier_test.cpp
  unit/modeling/modeling_test.cpp
  unit/lang/modeling_builtins_test.cpp
  unit/modeling/molecule_model_test.cpp
  unit/modeling/height_solid_test.cpp
  unit/raster/clip_test.cpp
  unit/raster/lines_test.cpp
  unit/raster/rasterizer_test.cpp
  unit/raytrace/ray_tracer_test.cpp
  unit/raytrace/ray_texture_test.cpp
  unit/raytrace/ray_bvh_test.cpp
  unit/render/renderer_geometry_test.cpp
  unit/render/renderer_lighting_test.cpp
  unit/render/renderer_test.cpp
  unit/render/view_test.cpp
  unit/render/stereo_test.cpp
  unit/render/vanishing_test.cpp
  unit/render/axes_test.cpp
  unit/render/transparency_test.cpp
  unit/render/texture_test.cpp
  unit/scene/scene_test.cpp
  unit/shading/lighting_batch_test.cpp
  unit/shading/lighting_test.cpp
  unit/shading/shadow_map_test.cpp
  unit/text/text_shape_test.cpp
)
target_include_directories(r3d_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_compile_definitions(r3d_unit_tests PRIVATE
  R3D_TEST_DATA_DIR="${R3D_TEST_DATA_DIR}" R3D_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(r3d_unit_tests PRIVATE -Wall -Wextra)
# Catch2 2's single header is most of a test file's compile time: parsed once for all of them.
# main.cpp defines CATCH_CONFIG_MAIN before including it, so it cannot take the shared one.
target_precompile_headers(r3d_unit_tests PRIVATE <catch2/catch.hpp> <string> <vector>)
set_source_files_properties(unit/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# libpng reads back what the PNG writer wrote (unit/io/png_write_test.cpp).
find_package(PNG REQUIRED)
target_link_libraries(r3d_unit_tests PRIVATE render3d::render3d Catch2::Catch2 PNG::PNG)

# Test names become ctest names: avoid ';' in them (CMake splits the name into two tests).
# "-w NoTests" makes a name that matches nothing fail instead of passing silently.
catch_discover_tests(r3d_unit_tests
  TEST_SPEC "~[raytrace]"
  EXTRA_ARGS -w NoTests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS unit)
# The ray tracer's tests keep ASan and UBSan but not the leak check: LeakSanitizer's exit-time
# scan crashes on Embree's TBB worker threads (TBB is not instrumented), as in cli.raytrace.
catch_discover_tests(r3d_unit_tests
  TEST_SPEC "[raytrace]"
  EXTRA_ARGS -w NoTests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS unit ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The command-line tool (tests/cli), and every example of docs/gallery.md and docs/drawings.md
# rendered (into the build folder, so the check leaves docs/ alone).
if(TARGET render3d_cli)
  add_test(NAME gallery COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/docs/gallery.py
    --render3d $<TARGET_FILE:render3d_cli> --out ${PROJECT_BINARY_DIR}/gallery --markdown "")
  add_test(NAME drawings COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/docs/drawings.py
    --render3d $<TARGET_FILE:render3d_cli> --out ${PROJECT_BINARY_DIR}/drawings --markdown "")
  add_test(NAME batch_pictures COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/docs/batch.py
    --render3d $<TARGET_FILE:render3d_cli> --out ${PROJECT_BINARY_DIR}/batch_pictures --data ${R3D_TEST_DATA_DIR} --quick)
  function(r3d_add_cli_test name script)
    add_test(NAME ${name} COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script}
      $<TARGET_FILE:render3d_cli>)
    set_tests_properties(${name} PROPERTIES LABELS cli)
  endfunction()
  r3d_add_cli_test(cli cli_test.py)
  r3d_add_cli_test(cli.views views_test.py)
  r3d_add_cli_test(cli.molecule_terrain molecule_terrain_test.py)
  r3d_add_cli_test(cli.modeling modeling_test.py)
  r3d_add_cli_test(cli.startup startup_test.py)
  r3d_add_cli_test(cli.raytrace raytrace_test.py)
  r3d_add_cli_test(cli.batch batch_test.py)
endif()

# The library's house rules (tests/lint).
add_test(NAME lint.include_order COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lint/include_order.py
  ${PROJECT_SOURCE_DIR})
add_test(NAME lint.test_names COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lint/test_names.py
  ${PROJECT_SOURCE_DIR})
# Labelled, so that `ctest -L lint` runs them (without a label it ran none).
set_tests_properties(lint.include_order lint.test_names PROPERTIES LABELS lint)

# The installed package used by a project of its own (tests/consumer).
add_test(NAME install.consumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer
  -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.cmake)

# The Python module's tests (tests/python), when a venv has it installed.
include(${PROJECT_SOURCE_DIR}/bindings/python/tests.cmake)

# The standard library (lib/r3d/lang/stdlib): every module against live OpenSCAD (skipped
# without it unless R3D_REQUIRE_REFERENCE is ON: reference_tools.cmake).
include(reference_tools.cmake)
if(TARGET render3d_cli)
  r3d_find_reference_tool(OPENSCAD_EXECUTABLE openscad)
  r3d_add_tool_test(NAME stdlib TOOL OPENSCAD_EXECUTABLE PROGRAM openscad
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/stdlib/stdlib_test.py
      $<TARGET_FILE:render3d_cli> --openscad ${OPENSCAD_EXECUTABLE})
  set_tests_properties(stdlib PROPERTIES LABELS "stdlib;openscad" TIMEOUT 600)
endif()

# BOSL2's own test suite with openscad-test's rules, one entry of every file (the whole
# suite by hand: tests/bosl2/bosl2_suite.py --all, docs/openscad-compat.md).
if(TARGET render3d_cli)
  add_test(NAME bosl2.suite COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bosl2/bosl2_suite.py
    --render3d $<TARGET_FILE:render3d_cli> --bosl2 ${R3D_TEST_DATA_DIR}/BOSL2 --jobs 2)
  set_tests_properties(bosl2.suite PROPERTIES LABELS bosl2 PROCESSORS 2 TIMEOUT 900)
endif()

# Issue 14's attacks on output files, readers and diagnostics (docs/security.md).
if(TARGET render3d_cli)
  add_test(NAME cli.security COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/security/security_test.py
    $<TARGET_FILE:render3d_cli>)
  set_tests_properties(cli.security PROPERTIES LABELS cli TIMEOUT 600
    ENVIRONMENT "R3D_TEST_DATA_DIR=${R3D_TEST_DATA_DIR}")
  # The editor server's (items 4, 8, 9, 10): deadlines, cancellation, slow clients, other
  # sites' pages, files outside the scene's folder.
  add_test(NAME editor.security COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/security/editor_security_test.py
    $<TARGET_FILE:render3d_cli>)
  set_tests_properties(editor.security PROPERTIES LABELS "editor;security" TIMEOUT 300 PROCESSORS 2)
endif()

# The web editor: API, page source model, the page in headless Chromium.
add_subdirectory(editor)
