# The Python tests (tests/python, pytest) as one CTest entry, `ctest -L python`.
# Included from tests/CMakeLists.txt (after R3D_TEST_DATA_DIR is set).
# It runs the Python of a venv (R3D_PYTHON_VENV, default .venv at the repository root) with
# numpy and pytest, on the module this build made (R3D_BUILD_PYTHON, on when pybind11 is
# found), else on one `pip install ./bindings/python` put in the venv; without the venv there
# is no test, and with no module at all the test reports "skipped" (exit 77). The tests
# compare against this build's CLI (R3D_CLI).
set(R3D_PYTHON_VENV "${PROJECT_SOURCE_DIR}/.venv" CACHE PATH
    "Python venv with render3d installed (pip install ./bindings/python), for the python test")
if(EXISTS "${R3D_PYTHON_VENV}/bin/python")
  set(_r3d_py_env R3D_TEST_DATA_DIR=${R3D_TEST_DATA_DIR})
  # The module this build made (bindings/python/CMakeLists.txt), before any installed one.
  if(TARGET _render3d AND R3D_PYTHON_PACKAGE_DIR)
    get_filename_component(_r3d_py_path ${R3D_PYTHON_PACKAGE_DIR} DIRECTORY)
    list(APPEND _r3d_py_env PYTHONPATH=${_r3d_py_path})
  endif()
  if(TARGET render3d_cli)
    list(APPEND _r3d_py_env R3D_CLI=$<TARGET_FILE:render3d_cli>)
  endif()
  add_test(NAME python
    COMMAND ${CMAKE_COMMAND} -E env ${_r3d_py_env}
      ${R3D_PYTHON_VENV}/bin/python -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  # Alone, so that the two-threads test finds both cores free.
  set_tests_properties(python PROPERTIES LABELS python SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL ON)
  unset(_r3d_py_env)
else()
  message(STATUS "python test: no venv at ${R3D_PYTHON_VENV} (see docs/python.md)")
endif()
