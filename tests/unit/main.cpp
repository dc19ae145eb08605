// The single main of r3d_unit_tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
