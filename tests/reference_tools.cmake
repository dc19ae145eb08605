# POV-Ray and OpenSCAD, the tools that the reference tests (reference/) and the stdlib test
# run live. A build that does not run those tests needs neither: without one, its tests are
# still registered but skip, saying why. R3D_REQUIRE_REFERENCE=ON (CI, .ci/test-all.sh) makes
# a missing tool a configure error instead.
include_guard(GLOBAL)
option(R3D_REQUIRE_REFERENCE "Fail to configure when povray or openscad (the reference tests' tools) is missing" OFF)

# r3d_find_reference_tool(VAR PROGRAM): the cache variable VAR holds PROGRAM's path (set it
# to choose one); when PROGRAM is not there, VAR is false in the caller's scope.
function(r3d_find_reference_tool var program)
  find_program(${var} ${program})
  if(${var} AND EXISTS "${${var}}")
    return()
  endif()
  if(R3D_REQUIRE_REFERENCE)
    message(FATAL_ERROR "${program} not found (${var}=${${var}}): the reference tests need it, and "
      "R3D_REQUIRE_REFERENCE is ON. Install ${program}, set ${var} to its path, or configure "
      "with -DR3D_REQUIRE_REFERENCE=OFF to skip those tests.")
  endif()
  get_property(told GLOBAL PROPERTY R3D_TOLD_${var})
  if(NOT told)
    message(STATUS "${program} not found (${var}): its tests will be skipped "
      "(set R3D_REQUIRE_REFERENCE=ON to make this an error)")
    set_property(GLOBAL PROPERTY R3D_TOLD_${var} TRUE)
  endif()
  set(${var} "${var}-NOTFOUND" PARENT_SCOPE)
endfunction()

# r3d_add_tool_test(NAME name TOOL var PROGRAM program COMMAND ...): add_test(NAME name
# COMMAND ...) when the tool in var was found; otherwise a test of the same name that prints
# why it does not run and counts as skipped. Set its labels afterwards, as for any test.
function(r3d_add_tool_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;TOOL;PROGRAM" "COMMAND")
  if(${arg_TOOL})
    add_test(NAME ${arg_NAME} COMMAND ${arg_COMMAND})
  else()
    set(why "${arg_PROGRAM} not found: reference tests skipped (set R3D_REQUIRE_REFERENCE=ON to make this an error)")
    add_test(NAME ${arg_NAME} COMMAND ${CMAKE_COMMAND} -E echo "${why}")
    set_tests_properties(${arg_NAME} PROPERTIES SKIP_REGULAR_EXPRESSION "reference tests skipped")
  endif()
endfunction()
