# The Python module render3d (SPEC §4): pybind11 over the render3d library, built as part of
# the one CMake project. `pip install ./bindings/python` (scikit-build-core) configures the
# repository root with -DR3D_BUILD_PYTHON=ON; see pyproject.toml.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_render3d MODULE
  src/module.cpp
  src/py_errors.cpp
  src/py_image.cpp
  src/py_compare.cpp
  src/py_mesh.cpp
  src/py_scene.cpp
  src/py_solid.cpp
  src/py_render.cpp
  src/py_views.cpp
)
target_compile_definitions(_render3d PRIVATE R3D_VERSION="${PROJECT_VERSION}")
# -Wno-stringop-overflow: GCC 12 false positives on std::string concatenation under LTO.
target_compile_options(_render3d PRIVATE -Wall -Wextra -Wno-stringop-overflow -ffp-contract=off)
target_link_options(_render3d PRIVATE -Wno-stringop-overflow)
target_link_libraries(_render3d PRIVATE render3d::render3d)

# In a build of the whole project (not pip's), the package is assembled in the build folder,
# python/render3d/, so that the Python tests import the module this build made (PYTHONPATH)
# without a second build of the library by pip. The image plugin is found in the build tree
# (image_plugin.cpp).
if(NOT DEFINED SKBUILD_PROJECT_NAME)
  set(R3D_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/render3d)
  set(R3D_PYTHON_PACKAGE_DIR ${R3D_PYTHON_PACKAGE_DIR} PARENT_SCOPE)  # for tests.cmake
  set_target_properties(_render3d PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${R3D_PYTHON_PACKAGE_DIR})
  foreach(f __init__.py batch.py _render3d.pyi py.typed)
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/render3d/${f} ${R3D_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
  endforeach()
  # The standard library where the wheel has it (a link: edits show without a rebuild).
  file(MAKE_DIRECTORY ${R3D_PYTHON_PACKAGE_DIR}/libraries)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/lib/r3d/lang/stdlib/render3d ${R3D_PYTHON_PACKAGE_DIR}/libraries/render3d SYMBOLIC)
endif()

# Into the wheel's render3d/ package, next to the pure-Python files (pyproject.toml's
# wheel.packages). Only this component is installed, not the C++ library and headers.
if(DEFINED SKBUILD_PROJECT_NAME)
  set(R3D_PYTHON_INSTALL_DIR ${SKBUILD_PROJECT_NAME})
else()
  set(R3D_PYTHON_INSTALL_DIR render3d)
endif()
install(TARGETS _render3d LIBRARY DESTINATION ${R3D_PYTHON_INSTALL_DIR} COMPONENT python)
# The image plugin (JPEG, TIFF, EXR) beside the module, where io/image_plugin.cpp looks first.
# The wheel keeps it but not OpenImageIO's ~250 libraries (tests/wheel/build_wheel.sh): it
# loads where the system has OpenImageIO 2.4 (Debian's libopenimageio2.4); PNG never needs it.
install(TARGETS render3d_oiio LIBRARY DESTINATION ${R3D_PYTHON_INSTALL_DIR} COMPONENT python)
# The ray tracer's Embree plugin likewise (it loads where the system has Embree 3 and TBB).
if(TARGET render3d_embree)
  install(TARGETS render3d_embree LIBRARY DESTINATION ${R3D_PYTHON_INSTALL_DIR} COMPONENT python)
endif()
# The wheel's fonts, for machines with none installed (text/font_lookup.cpp looks in fonts/
# beside the module): the Liberation fonts (SIL Open Font License) of the build machine, the
# same files the CLI's fontconfig finds there, so text() draws the same pixels.
if(DEFINED SKBUILD_PROJECT_NAME)
  find_path(R3D_LIBERATION_FONTS LiberationSans-Regular.ttf PATHS /usr/share/fonts/truetype/liberation2 REQUIRED)
  install(DIRECTORY ${R3D_LIBERATION_FONTS}/ DESTINATION ${R3D_PYTHON_INSTALL_DIR}/fonts COMPONENT python
    FILES_MATCHING PATTERN "*.ttf")
  install(FILES /usr/share/doc/fonts-liberation2/copyright DESTINATION ${R3D_PYTHON_INSTALL_DIR}/fonts
    RENAME LICENSE COMPONENT python)
endif()
# The standard library's .scad files (use <render3d/NAME.scad>) go into the package too, where
# lang/library_folder.cpp looks next to the module: render3d/libraries/render3d/.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/r3d/lang/stdlib/render3d DESTINATION ${R3D_PYTHON_INSTALL_DIR}/libraries
  COMPONENT python FILES_MATCHING PATTERN "*.scad")
