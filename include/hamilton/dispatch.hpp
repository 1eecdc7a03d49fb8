// hamilton/dispatch.hpp — which vector instructions the batch functions, trajectory
// sampling and mean() run on.
//
// A binary built for baseline x86-64 (a distribution package, CMake's Release without
// -march) still runs hamilton's hot loops with AVX2 + FMA or AVX-512 on CPUs that have them:
// each such loop is compiled once more inside a function with GCC/Clang's target attribute,
// and the first call asks the CPU (__builtin_cpu_supports) which one to run; the answer is
// cached. Header-only: nothing is linked but the compiler's own runtime (libgcc's or
// compiler-rt's CPU model). With GCC the clones round as the baseline code does (no FMA
// contraction): results within the batch functions' bounds of the scalar functions
// (batch.hpp: 1 eps for the product); Clang contracts inside them, up to 2 eps for the
// product, 6 for rotate and 4 for slerp (batch.hpp; tests/test_batch.cpp, "every dispatch path …"). One kernel contracts by
// design: georeference.hpp's fused loop on AVX-512 and AVX2 (kernels/georeference_avx512.hpp,
// kernels/georeference_avx2.hpp), within 2 eps of the plain loop (1.2 measured,
// tests/test_georeference.cpp).
//
// Compiled-in paths: those above what the build's own target already has (-march=native on
// an AVX-512 CPU leaves nothing to dispatch to), on x86-64 with GCC or Clang.
//
// Turning it off: define HAMILTON_DISABLE_DISPATCH before including hamilton (or as a
// compile definition: -DHAMILTON_DISABLE_DISPATCH) to compile only the build's own target;
// or, at run time, cap the level with hamilton::set_simd_limit (SimdLevel::baseline: the
// build's own target only), for instance to get the same bits on every machine of a fleet.
#pragma once

#include <hamilton/core/dispatch.hpp>
