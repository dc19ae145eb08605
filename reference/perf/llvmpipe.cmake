# llvmpipe_bench: Mesa llvmpipe reference timings (see llvmpipe_bench.c).
# Include from any CMake project; the target is added only when EGL and
# GLVND's libOpenGL are found, and is silently skipped otherwise.
# Needs the C language enabled in the including project.

set(OpenGL_GL_PREFERENCE GLVND)  # link libOpenGL, not legacy libGL (no GLX needed)
find_package(OpenGL QUIET COMPONENTS EGL OpenGL)

if(OpenGL_EGL_FOUND AND OpenGL_OpenGL_FOUND)
  add_executable(llvmpipe_bench ${CMAKE_CURRENT_LIST_DIR}/llvmpipe_bench.c)
  set_target_properties(llvmpipe_bench PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  find_library(R3D_LIBM m)
  target_link_libraries(llvmpipe_bench PRIVATE OpenGL::EGL OpenGL::OpenGL
                        $<$<BOOL:${R3D_LIBM}>:${R3D_LIBM}>)
else()
  message(STATUS "llvmpipe_bench: EGL/OpenGL not found, skipping")
endif()
