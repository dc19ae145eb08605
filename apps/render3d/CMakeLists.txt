add_executable(render3d_cli main.cpp cli_options.cpp stop_watcher.cpp views_options.cpp
  batch/batch_command.cpp batch/batch_jobs.cpp batch/process_pool.cpp batch/sha256.cpp)
set_target_properties(render3d_cli PROPERTIES OUTPUT_NAME render3d)
target_compile_options(render3d_cli PRIVATE -Wall -Wextra)
target_link_libraries(render3d_cli PRIVATE render3d::render3d CLI11::CLI11 fmt::fmt)
# SHA-256 of batch outputs and inputs (batch/sha256.cpp): nettle, one small library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
target_link_libraries(render3d_cli PRIVATE PkgConfig::NETTLE)
install(TARGETS render3d_cli RUNTIME DESTINATION bin)
include(editor/editor.cmake)
