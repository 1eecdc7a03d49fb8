// The test programs' precompiled header: what nearly every test parses (Catch2, Eigen, the
// standard library), and nothing of hamilton's, so that a test's own definitions
// (HAMILTON_BATCH_STREAMING_BYTES, say) still reach hamilton's headers. Built once per
// compile-flag set (tests/CMakeLists.txt).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
