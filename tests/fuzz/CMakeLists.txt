# libFuzzer targets (-DR3D_FUZZ=ON with clang; see docs/testing.md): the whole library is
# built with coverage and ASan+UBSan by the top-level R3D_FUZZ block, the targets link
# libFuzzer's main. Build only these: cmake --build build-fuzz --target fuzz_all
add_library(r3d_fuzz_bodies STATIC fuzz_bodies.cpp fuzz_csg_body.cpp)
target_link_libraries(r3d_fuzz_bodies PUBLIC render3d::render3d)

add_custom_target(fuzz_all)
foreach(target parse eval mesh csg)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE r3d_fuzz_bodies)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_all fuzz_${target})
endforeach()
