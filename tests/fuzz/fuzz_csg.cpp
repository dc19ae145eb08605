// libFuzzer entry point: see fuzz_bodies.h (csg_one) and docs/testing.md.
#include "fuzz_bodies.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  r3d::fuzz::csg_one(data, size);
  return 0;
}
